"""Failure accounting of one run: each failure once with whether it was recovered (from
the trace), per failure kind how often it was raised and recovered, and which kind
ended the run, so that a batch of trials can be summed kind by kind.
"""
from __future__ import annotations

from typing import Any

from .trace import TraceEvent

# Trials that ended without a plan failure of the taxonomy: the simulated clock ran out,
# or the trial itself crashed (an exception in the executive, a dead worker).
TIME_LIMIT = "time_limit"
CRASHED = "error"


def failure_kinds(failures: list[dict[str, Any]]) -> dict[str, dict[str, int]]:
    """``{kind: {"raised": n, "recovered": m}}`` over a trial's failures, kinds sorted."""
    kinds: dict[str, dict[str, int]] = {}
    for failure in failures:
        entry = kinds.setdefault(str(failure["kind"]), {"raised": 0, "recovered": 0})
        entry["raised"] += 1
        entry["recovered"] += bool(failure.get("recovered"))
    return dict(sorted(kinds.items()))


def ended_by(success: bool, final_failure: dict[str, Any] | None, error: str | None = None) -> str | None:
    """The kind that ended a failed trial: its final failure's kind, ``time_limit`` when
    it ran out of simulated time, ``error`` when it crashed; None for a success."""
    if error is not None:
        return CRASHED
    if success:
        return None
    return str(final_failure["kind"]) if final_failure else TIME_LIMIT


def failure_summary(events: list[TraceEvent]) -> list[dict[str, Any]]:
    """Each failure that reached a plan's recover slot or a choice of alternatives, once,
    with whether it was recovered (a handler on its way up retried, returned or took the
    next alternative, and that task succeeded)."""
    ends = {e.task: e.data.get("status") for e in events if e.event == "end"}
    seen: dict[tuple[str, float, str], dict[str, Any]] = {}
    for event in (e for e in events if e.event == "recover"):
        origin = event.data.get("origin", {})
        key = (event.data["failure"], origin.get("time", event.time), origin.get("goal", ""))
        entry = seen.setdefault(key, {"kind": key[0], "goal": key[2], "time": round(key[1], 3),
                                      "recovered": False})
        if event.data["decision"] in ("retry", "return", "next") and ends.get(event.task) == "succeeded":
            entry["recovered"] = True
    return list(seen.values())
