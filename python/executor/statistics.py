"""Execution statistics of a run, as in the paper's Figure 8.

Per class of basic plan (navigation, turning, left arm, right arm): the time it was
active, how often it was called, and the distance (m) or angle (degrees) it covered,
read from the trace's perform records: each holds how far the base and the hands moved
while it ran, from the robot's own state.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .trace import TraceEvent

CLASSES = ("navigation", "turning", "left arm", "right arm")


@dataclass
class PlanClassStats:
    name: str
    duration_s: float = 0.0
    count: int = 0
    total: float = 0.0
    unit: str = "m"


def plan_classes(goal: str, params: dict) -> list[str]:
    """The classes of Figure 8 that a basic goal counts for."""
    if goal == "base_navigate":
        return ["navigation"]
    if goal == "base_turn":
        return ["turning"]
    if goal == "arms_pose" or (goal == "wrist_turn" and params.get("arm") == "both"):
        return ["left arm", "right arm"]
    if goal in ("arm_pose", "arm_joints", "wrist_turn") and params.get("arm") in ("left", "right"):
        return [f"{params['arm']} arm"]
    return []


def execution_statistics(events: list[TraceEvent]) -> dict[str, PlanClassStats]:
    """The statistics of the perform records among ``events`` (one run's)."""
    stats = {name: PlanClassStats(name, unit="deg" if name == "turning" else "m") for name in CLASSES}
    starts = {e.task: e for e in events if e.event == "start" and e.data.get("kind") == "perform"}
    for end in (e for e in events if e.event == "end"):
        start = starts.get(end.task)
        if start is None:
            continue
        moved = end.data.get("moved", {})
        for name in plan_classes(start.data["label"], start.data.get("params", {})):
            entry = stats[name]
            entry.count += 1
            entry.duration_s += end.time - start.time
            if name == "navigation":
                entry.total += float(moved.get("base", 0.0))
            elif name == "turning":
                entry.total += math.degrees(float(moved.get("turn", 0.0)))
            else:
                entry.total += float(moved.get(name.split()[0], 0.0))
    return stats
