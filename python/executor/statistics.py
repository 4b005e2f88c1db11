"""Execution statistics of a run, as in the paper's Figure 8.

Per class of basic plan (navigation, turning, left arm, right arm): the time it was
active, how often it was called, and the distance (m) or angle (degrees) it covered,
measured from the robot's own state:

* navigation: the ``base_navigate`` goals, with the distance the base drove while each
  ran (the perform record's ``moved``);
* turning: every rotation of the base on the spot, whether a ``base_turn`` goal or the
  turn a ``base_navigate`` makes where it stands (the trace's ``turn`` records, which the
  executive's odometer writes), with the angle turned. A turn inside a navigation is
  active time of both rows, as the robot was doing both;
* left and right arm: the arm goals of that arm, with the path of its hand.

So the navigation and turning sums are the odometer's translation and rotation on the
spot (rotation while driving is part of the drive), and each arm's sum its hand's path
while that arm's goals ran.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .trace import TraceEvent

CLASSES = ("navigation", "turning", "left arm", "right arm")


@dataclass
class PlanClassStats:
    name: str
    duration_s: float = 0.0
    count: int = 0
    total: float = 0.0
    unit: str = "m"

    def as_dict(self) -> dict[str, Any]:
        return {"duration_s": round(self.duration_s, 3), "count": self.count,
                "sum": round(self.total, 3), "unit": self.unit}


def plan_classes(goal: str, params: dict) -> list[str]:
    """The classes of Figure 8 whose calls a basic goal counts for (turning counts the
    turns themselves, see ``execution_statistics``)."""
    if goal == "base_navigate":
        return ["navigation"]
    if goal == "arms_pose" or (goal == "wrist_turn" and params.get("arm") == "both"):
        return ["left arm", "right arm"]
    if goal in ("arm_pose", "arm_joints", "wrist_turn") and params.get("arm") in ("left", "right"):
        return [f"{params['arm']} arm"]
    return []


def execution_statistics(events: list[TraceEvent]) -> dict[str, PlanClassStats]:
    """The statistics of the perform and turn records among ``events`` (one run's)."""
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
            entry.total += float(moved.get("base" if name == "navigation" else name.split()[0], 0.0))
    turning = stats["turning"]
    for turn in (e for e in events if e.event == "turn"):
        turning.count += 1
        turning.duration_s += turn.time - float(turn.data["since"])
        turning.total += math.degrees(float(turn.data["angle"]))
    return stats
