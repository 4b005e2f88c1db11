"""Execution statistics of a run, as in the paper's Figure 8.

Per class of basic plan: the time it was active, how often it was called, and the
distance (m) or angle (degrees) it covered, measured from the robot's own state. The
classes are those of the basic goals' class column in the knowledge base's table
(``prolog/robot_interface.pl``), in its order; what each measures is here:

* navigation: the goals of that class (``base_navigate``), with the distance the base
  drove while each ran (the perform record's ``moved``);
* turning: every rotation of the base on the spot, whether a goal of that class
  (``base_turn``) or the turn a navigation makes where it stands (the trace's ``turn``
  records, which the executive's odometer writes), with the angle turned. A turn inside
  a navigation is active time of both rows, as the robot was doing both;
* left and right arm (the class ``arm``): the goals that occupy that arm, with the path
  of its hand.

So the navigation and turning sums are the odometer's translation and rotation on the
spot (rotation while driving is part of the drive), and each arm's sum its hand's path
while that arm's goals ran.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from .trace import TraceEvent
from .vocabulary import ARMS, BasicGoal

# The rows of Figure 8 that each class of the table's class column stands for, and the
# unit of their sums.
ROWS = {"navigation": ("navigation",), "turning": ("turning",), "arm": tuple(f"{arm} arm" for arm in ARMS),
        "none": ()}
UNITS = {"turning": "deg"}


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


def plan_classes(basic_goals: Mapping[str, BasicGoal]) -> tuple[str, ...]:
    """The rows of Figure 8, in the order the table's class column first names them.

    Raises ValueError for a class this module does not measure."""
    unknown = sorted({g.figure8 for g in basic_goals.values() if g.figure8 not in ROWS})
    if unknown:
        raise ValueError(f"the basic goals' classes {', '.join(unknown)} are no rows of Figure 8 "
                         f"(known: {', '.join(ROWS)})")
    return tuple(dict.fromkeys(row for g in basic_goals.values() for row in ROWS[g.figure8]))


def goal_classes(basic_goals: Mapping[str, BasicGoal], goal: str, params: Mapping[str, Any]) -> list[str]:
    """The rows of Figure 8 whose calls a basic goal counts for (turning counts the
    turns themselves, see ``execution_statistics``)."""
    basic = basic_goals.get(goal)
    if basic is None or basic.figure8 in ("turning", "none"):
        return []
    if basic.figure8 == "arm":
        return [f"{arm} arm" for arm in basic.arms(params)]
    return list(ROWS[basic.figure8])


def execution_statistics(events: list[TraceEvent],
                         basic_goals: Mapping[str, BasicGoal]) -> dict[str, PlanClassStats]:
    """The statistics of the perform and turn records among ``events`` (one run's)."""
    stats = {name: PlanClassStats(name, unit=UNITS.get(name, "m")) for name in plan_classes(basic_goals)}
    starts = {e.task: e for e in events if e.event == "start" and e.data.get("kind") == "perform"}
    for end in (e for e in events if e.event == "end"):
        start = starts.get(end.task)
        if start is None:
            continue
        moved = end.data.get("moved", {})
        for name in goal_classes(basic_goals, start.data["label"], start.data.get("params", {})):
            entry = stats[name]
            entry.count += 1
            entry.duration_s += end.time - start.time
            entry.total += float(moved.get("base" if name == "navigation" else name.split()[0], 0.0))
    turning = stats.get("turning")
    for turn in (e for e in events if e.event == "turn" and turning is not None):
        turning.count += 1
        turning.duration_s += turn.time - float(turn.data["since"])
        turning.total += math.degrees(float(turn.data["angle"]))
    return stats
