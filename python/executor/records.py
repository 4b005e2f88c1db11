"""The two JSON-lines files of chores: traces (``chores run --trace``) and trials
(``chores trials --out``), read back, told apart, and a trials file appended to safely.

A trials file is appended one whole line per finished trial, flushed and synced before
the next, so after Ctrl-C or a killed process it holds each finished trial once; at most
its last line is partial (no newline yet). Readers ignore that line and ``TrialsFile``
cuts it off before it appends again, so the trial is run and written anew.
"""
from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from .trace import TraceEvent
from .usage import UsageError

TRACE = "trace"
TRIALS = "trials"


def _is_trace_record(record: Any) -> bool:
    return isinstance(record, dict) and isinstance(record.get("event"), str) \
        and isinstance(record.get("task"), int) and isinstance(record.get("t"), (int, float))


def _is_trial_record(record: Any) -> bool:
    return isinstance(record, dict) and isinstance(record.get("seed"), int) \
        and isinstance(record.get("success"), bool) and isinstance(record.get("goal"), str)


def read_lines(path: Path) -> tuple[list[dict[str, Any]], int]:
    """The complete lines of a JSON-lines file as dicts, and the length in bytes of the
    part they fill (a partial last line, after it, is left out).

    Raises UsageError when the file is missing or a complete line is no JSON object."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise UsageError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise UsageError(f"{path}: is a folder, not a file") from None
    complete = data.rfind(b"\n") + 1
    records = []
    for number, line in enumerate(data[:complete].splitlines(), start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except (json.JSONDecodeError, UnicodeDecodeError):
            raise UsageError(f"{path}:{number}: not a JSON line, so not a trace or trials file") from None
        if not isinstance(record, dict):
            raise UsageError(f"{path}:{number}: not a JSON object, so not a trace or trials file")
        records.append(record)
    return records, complete


def file_kind(path: Path, records: list[dict[str, Any]]) -> str:
    """``trace`` or ``trials``, from the records of the file; UsageError for neither."""
    if not records:
        raise UsageError(f"{path}: holds no complete record, neither a trace nor trials")
    if all(_is_trace_record(r) for r in records):
        return TRACE
    if all(_is_trial_record(r) for r in records):
        return TRIALS
    raise UsageError(f"{path}: neither a trace (chores run --trace) nor trials (chores trials --out)")


def trace_events(records: list[dict[str, Any]]) -> list[TraceEvent]:
    """Trace records back as the TraceEvents they were written from."""
    events = []
    for record in records:
        data = {k: v for k, v in record.items() if k not in ("event", "task", "t")}
        events.append(TraceEvent(record["event"], record["task"], float(record["t"]), data))
    return events


def read_trace(path: Path) -> list[TraceEvent]:
    records, _ = read_lines(path)
    if file_kind(path, records) != TRACE:
        raise UsageError(f"{path}: holds trials, not a trace")
    return trace_events(records)


def read_trials(path: Path) -> list[dict[str, Any]]:
    records, _ = read_lines(path)
    if file_kind(path, records) != TRIALS:
        raise UsageError(f"{path}: is a trace, not trials")
    return records


class TrialsFile:
    """A trials file to append to: what it holds already is read and checked first, and
    nothing is written until ``open`` (so bad input leaves it as it was)."""

    def __init__(self, path: Path, goal: str) -> None:
        self.path = path
        self.records: list[dict[str, Any]] = []
        self._complete = 0
        self._fd: int | None = None
        if path.exists():
            records, self._complete = read_lines(path)
            if records:
                if file_kind(path, records) != TRIALS:
                    raise UsageError(f"{path}: is a trace, not trials; give another --out")
                goals = {r["goal"] for r in records}
                if goals != {goal}:
                    raise UsageError(f"{path}: holds trials of {', '.join(sorted(goals))}, "
                                     f"not of {goal}; give another --out")
            self.records = records

    def seeds(self) -> set[int]:
        return {int(r["seed"]) for r in self.records}

    def open(self) -> None:
        """Cut off a partial last line, then open for appending."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT, 0o644)
        os.ftruncate(self._fd, self._complete)
        os.lseek(self._fd, 0, os.SEEK_END)

    def append(self, record: dict[str, Any]) -> None:
        """One line, written whole in one call and synced to disk before returning."""
        line = (json.dumps(record, sort_keys=True) + "\n").encode()
        written = 0
        while written < len(line):
            written += os.write(self._fd, line[written:])
        os.fsync(self._fd)
        self.records.append(record)

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
