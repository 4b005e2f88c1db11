"""Trials: seeded runs of one goal, each a JSON record, as a worker process runs them.

A ``TrialRunner`` lives in a worker (a process of the local pool or a Ray actor) and
serves many trials with one knowledge base. Every trial builds a new simulator and the
executive resets the beliefs first, so a trial's record depends on its seed alone: it
equals ``chores run GOAL --seed S --json`` but for the wall time. A trial that raises
is recorded as a failed trial with its error (``crash_record``), and its worker is
replaced, so that nothing of the crash reaches the next trial.
"""
from __future__ import annotations

import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .accounting import ended_by
from .bridge import KnowledgeBase
from .runs import RunSettings, run_once


@dataclass(frozen=True)
class TrialConfig:
    """What every trial of a batch shares: the goal (a term, as text), the run settings,
    and the folder for one trace per trial (``seed-S.jsonl``), if any."""

    goal: str
    settings: RunSettings
    trace_dir: Path | None = None

    def trace_path(self, seed: int) -> Path | None:
        return None if self.trace_dir is None else self.trace_dir / f"seed-{seed}.jsonl"


def crash_record(goal: str, seed: int, error: str, wall_time_s: float = 0.0) -> dict[str, Any]:
    """The record of a trial that did not run to its end: failed, with its error."""
    return {"goal": goal, "seed": seed, "success": False, "verified": None,
            "sim_time_s": None, "wall_time_s": round(wall_time_s, 3),
            "failures": [], "injected_faults": [], "final_failure": None,
            "failure_kinds": {}, "ended_by": ended_by(False, None, error),
            "statistics": {}, "odometry": {}, "error": error}


class TrialRunner:
    """Runs the trials of one batch in this process; loads the knowledge base once."""

    def __init__(self, config: TrialConfig) -> None:
        self.config = config
        self.kb = KnowledgeBase(user_files=config.settings.load)

    def run(self, seed: int) -> dict[str, Any]:
        """The record of the trial with ``seed``; a crash record if it raised."""
        started = time.perf_counter()
        try:
            result = run_once(self.kb, self.config.settings, self.config.goal, seed,
                              self.config.trace_path(seed))
        except Exception as error:  # noqa: BLE001 - any crash is the trial's outcome
            detail = "".join(traceback.format_exception_only(type(error), error)).strip()
            return crash_record(self.config.goal, seed, detail, time.perf_counter() - started)
        return result.summary()
