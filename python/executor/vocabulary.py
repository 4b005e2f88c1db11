"""The knowledge base's tables of basic goals and control structures, as Python reads them.

Both are declared once, in Prolog: the basic goals of the robot interface in
``prolog/robot_interface.pl`` (parameters, the channel each occupies, the class of
Figure 8 it counts for), the control structures in ``prolog/control_structures.pl``.
``KnowledgeBase`` reads them when it starts; the interpreter builds its dispatch from the
control structures, the execution statistics their rows from the basic goals, and
``check_robot_goals`` holds the simulator's robot to the table.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable, Mapping

ARMS = ("left", "right")


@dataclass(frozen=True)
class BasicGoal:
    """A basic goal of the robot interface: a row of ``robot_interface:basic_goal/5``."""

    name: str
    params: tuple[str, ...]
    channel: str     # base, camera, arm, both_arms or hand
    figure8: str     # navigation, turning, arm or none

    def arms(self, params: Mapping[str, Any]) -> tuple[str, ...]:
        """The arms a call with ``params`` occupies (none for a base, hand or camera goal)."""
        if self.channel == "both_arms" or (self.channel == "arm" and params.get("arm") == "both"):
            return ARMS
        if self.channel == "arm" and params.get("arm") in ARMS:
            return (str(params["arm"]),)
        return ()


@dataclass(frozen=True)
class ControlStructure:
    """A control structure of plans: a row of ``control_structures:control_structure/3``."""

    name: str
    arity: int
    run_by: str      # executive (the interpreter has a class for it) or expansion


def basic_goals_from(rows: Iterable[Mapping[str, Any]]) -> dict[str, BasicGoal]:
    """The basic goals by name, in the table's order, from ``executive_basic_goals/1``."""
    goals = (BasicGoal(str(row["name"]), tuple(str(p) for p in row["params"]), str(row["channel"]),
                       str(row["figure8"])) for row in rows)
    return {goal.name: goal for goal in goals}


def control_structures_from(rows: Iterable[Mapping[str, Any]]) -> tuple[ControlStructure, ...]:
    """The control structures in the table's order, from ``executive_control_structures/1``."""
    return tuple(ControlStructure(str(row["name"]), int(row["arity"]), str(row["run_by"])) for row in rows)


class RobotMismatch(ValueError):
    """The simulator's robot does not run the basic goals of the knowledge base's table."""


def check_robot_goals(table: Mapping[str, BasicGoal], registry: Mapping[str, Any]) -> None:
    """The robot's registry (name -> an entry with ``params`` and ``channel``) runs every
    basic goal of the table, with the same parameters and channel, and no other.

    Raises RobotMismatch listing every difference."""
    problems = [f"the robot has no controller for the basic goal {name!r}" for name in table
                if name not in registry]
    problems += [f"the robot's basic goal {name!r} is not in the table of prolog/robot_interface.pl"
                 for name in registry if name not in table]
    for name in (n for n in table if n in registry):
        goal, entry = table[name], registry[name]
        if tuple(entry.params) != goal.params:
            problems.append(f"{name}: the table's parameters are {', '.join(goal.params)}; "
                            f"the robot's {', '.join(entry.params)}")
        if entry.channel != goal.channel:
            problems.append(f"{name}: the table's channel is {goal.channel}; the robot's {entry.channel}")
    if problems:
        raise RobotMismatch("the simulator's robot and the knowledge base's basic goals differ:\n  "
                            + "\n  ".join(problems))
