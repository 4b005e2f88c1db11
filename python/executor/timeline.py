"""The timeline of a run, as in the paper's Figure 8: when each step of the activity and
each class of basic plan was active, and when failures and recoveries happened.

Steps are the goals that the top goal's plan achieves directly (a step tried again is one
row with several bars); the plan classes are those of the execution statistics
(navigation and arm goals while they ran, turning while the base turned on the spot).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from .accounting import failure_summary
from .statistics import goal_classes, plan_classes
from .trace import TraceEvent
from .vocabulary import BasicGoal

RECOVERING = ("retry", "return", "next")   # decisions that try to go on after a failure


@dataclass(frozen=True)
class Bar:
    start: float
    end: float
    status: str        # succeeded, failed, evaporated, or running at the trace's end


@dataclass(frozen=True)
class Row:
    name: str
    bars: tuple[Bar, ...]


@dataclass(frozen=True)
class Mark:
    time: float
    kind: str
    recovered: bool


@dataclass(frozen=True)
class Timeline:
    goal: str
    start: float
    end: float
    steps: tuple[Row, ...]       # the top goal first, then its steps
    classes: tuple[Row, ...]     # navigation, turning, left arm, right arm
    failures: tuple[Mark, ...]   # each failure once, when it arose
    recoveries: tuple[float, ...]  # when a plan decided to go on after a failure


def build_timeline(events: list[TraceEvent], basic_goals: Mapping[str, BasicGoal]) -> Timeline:
    """The timeline of one run's trace events; the rows of its classes those of the basic
    goals' table (``KnowledgeBase.basic_goals``)."""
    rows = plan_classes(basic_goals)
    starts = {e.task: e for e in events if e.event == "start"}
    ends = {e.task: e for e in events if e.event == "end"}
    end_time = max((e.time for e in events), default=0.0)
    start_time = min((e.time for e in events), default=0.0)

    def bar(task: int) -> Bar:
        end = ends.get(task)
        return Bar(starts[task].time, end.time if end else end_time,
                   str(end.data.get("status")) if end else "running")

    achieves = [t for t, e in starts.items() if e.data.get("kind") == "achieve"]
    root = next((t for t in achieves if starts[t].data.get("parent", 0) == 0), None)

    def step_of(task: int) -> bool:
        parent = starts[task].data.get("parent", 0)
        while parent in starts and starts[parent].data.get("kind") != "achieve":
            parent = starts[parent].data.get("parent", 0)
        return parent == root

    steps: dict[str, list[Bar]] = {}
    if root is not None:
        steps[str(starts[root].data["label"])] = [bar(root)]
        for task in achieves:
            if task != root and step_of(task):
                steps.setdefault(str(starts[task].data["label"]), []).append(bar(task))

    classes: dict[str, list[Bar]] = {name: [] for name in rows}
    for task, start in starts.items():
        if start.data.get("kind") == "perform":
            for name in goal_classes(basic_goals, str(start.data["label"]), start.data.get("params", {})):
                classes[name].append(bar(task))
    for turn in (e for e in events if e.event == "turn"):
        classes["turning"].append(Bar(float(turn.data["since"]), turn.time, "succeeded"))

    return Timeline(
        goal=str(starts[root].data["label"]) if root is not None else "",
        start=start_time, end=end_time,
        steps=tuple(Row(name, tuple(bars)) for name, bars in steps.items()),
        classes=tuple(Row(name, tuple(classes[name])) for name in rows),
        failures=tuple(Mark(float(f["time"]), str(f["kind"]), bool(f["recovered"]))
                       for f in failure_summary(events)),
        recoveries=tuple(e.time for e in events
                         if e.event == "recover" and e.data.get("decision") in RECOVERING))
