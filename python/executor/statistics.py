"""Execution statistics of a run, as in the paper's Figure 8.

Per class of basic plan (navigation, turning, left arm, right arm): the time it was
active, how often it was called, and the distance (m) or angle (degrees) it covered,
read from the trace's perform records and the results the robot interface reported.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from .trace import Trace

CLASSES = ("navigation", "turning", "left arm", "right arm")


@dataclass
class PlanClassStats:
    name: str
    duration_s: float = 0.0
    count: int = 0
    total: float = 0.0
    unit: str = "m"


def plan_classes(goal: str, params: dict) -> list[str]:
    if goal == "base_navigate":
        return ["navigation"]
    if goal == "base_turn":
        return ["turning"]
    if goal == "arms_pose":
        return ["left arm", "right arm"]
    if goal in ("arm_pose", "arm_joints", "wrist_turn"):
        return [f"{params.get('arm')} arm"]
    return []


def execution_statistics(trace: Trace) -> dict[str, PlanClassStats]:
    stats = {name: PlanClassStats(name, unit="deg" if name == "turning" else "m") for name in CLASSES}
    starts = {e.task: e for e in trace.of_kind("start") if e.data.get("kind") == "perform"}
    for end in trace.of_kind("end"):
        start = starts.get(end.task)
        if start is None:
            continue
        result = end.data.get("result", {})
        for name in plan_classes(start.data["label"], start.data.get("params", {})):
            entry = stats[name]
            entry.count += 1
            entry.duration_s += end.time - start.time
            if name == "navigation":
                entry.total += float(result.get("distance", 0.0))
            elif name == "turning":
                entry.total += math.degrees(abs(float(result.get("angle", 0.0))))
            else:
                arm = name.split()[0]
                entry.total += float(result.get(f"{arm}_path_length", result.get("path_length", 0.0)))
    return stats


def format_statistics(stats: dict[str, PlanClassStats], total_time: float) -> str:
    lines = [f"{'plan':<12}{'duration':>12}{'count':>8}{'sum':>12}",
             f"{'(all)':<12}{total_time:>10.2f} s"]
    for s in stats.values():
        unit = "°" if s.unit == "deg" else " m"
        lines.append(f"{s.name:<12}{s.duration_s:>10.2f} s{s.count:>8}{s.total:>10.2f}{unit}")
    return "\n".join(lines)
