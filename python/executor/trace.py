"""The execution trace: the task tree as it ran, one record per event.

Records hold simulated time only (never wall time), and task ids are given in the order
tasks start, so the same seed gives the same trace, byte for byte.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator


@dataclass(frozen=True)
class TraceEvent:
    """One event of a run: a task started or ended, a failure was handled, a fact noted."""

    event: str
    task: int
    time: float
    data: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"event": self.event, "task": self.task, "t": round(self.time, 6), **self.data}


class Trace:
    """Collects TraceEvents; streams them to a JSON-lines file when one is given."""

    def __init__(self, path: Path | None = None) -> None:
        self.events: list[TraceEvent] = []
        self._next_id = 0
        self._file = open(path, "w", encoding="utf-8") if path is not None else None

    def new_task_id(self) -> int:
        self._next_id += 1
        return self._next_id

    def emit(self, event: str, task: int, time: float, **data: Any) -> None:
        record = TraceEvent(event, task, time, data)
        self.events.append(record)
        if self._file is not None:
            self._file.write(json.dumps(record.to_dict(), sort_keys=True) + "\n")
            self._file.flush()

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def of_kind(self, event: str) -> Iterator[TraceEvent]:
        return (e for e in self.events if e.event == event)

    def lines(self) -> list[str]:
        return [json.dumps(e.to_dict(), sort_keys=True) for e in self.events]
