"""Fluent conditions of plans: the robot's state and beliefs as fluents.

Plans write conditions as Prolog terms (``not(touching(left))``,
``believed(location_free(P, E))``); the knowledge base hands them over as dicts
``{"f": name, "args": [...]}``. ``FluentRegistry`` keeps one fluent per state quantity,
fed from the simulator every control tick, and one per believed query, re-evaluated
after every perception update; ``compile_condition`` builds a fluent network over them.
"""
from __future__ import annotations

import weakref
from typing import Any, Callable

from .failures import PlanError
from .fluents import Fluent, fl_and, fl_compare, fl_not, fl_or

HANDS = ("left", "right")


class FluentRegistry:
    """The fluents of the robot's state and of believed queries."""

    def __init__(self, believed: Callable[[str], bool]) -> None:
        self._believed = believed
        self.state: dict[str, Fluent] = {}
        for hand in HANDS:
            self.state[f"touching({hand})"] = Fluent(f"touching({hand})", False)
            self.state[f"arm_moving({hand})"] = Fluent(f"arm_moving({hand})", False)
        self.state["touching(both)"] = Fluent("touching(both)", False)
        self.state["base_moving"] = Fluent("base_moving", False)
        self.state["time"] = Fluent("time", 0.0)
        self._beliefs: weakref.WeakValueDictionary[str, Fluent] = weakref.WeakValueDictionary()

    def update_from_state(self, state: Any) -> None:
        """Feed the fluents from a RobotState (python/sim)."""
        for hand in HANDS:
            touch = state.touch[hand]
            self.state[f"touching({hand})"].set(bool(touch[0] and touch[1]))
            self.state[f"arm_moving({hand})"].set(bool(state.arm_moving[hand]))
        self.state["touching(both)"].set(self.state["touching(left)"].value
                                         and self.state["touching(right)"].value)
        self.state["base_moving"].set(bool(state.base_moving))
        self.state["time"].set(round(state.time, 6))

    def belief(self, query: str) -> Fluent:
        """The fluent of a believed query, evaluated now and after each perception."""
        fluent = self._beliefs.get(query)
        if fluent is None:
            fluent = Fluent(f"believed({query})", self._believed(query))
            self._beliefs[query] = fluent
        return fluent

    def refresh_beliefs(self) -> None:
        for query, fluent in list(self._beliefs.items()):
            fluent.set(self._believed(query))


def compile_condition(cond: Any, registry: FluentRegistry) -> Fluent:
    """A fluent for a condition dict from the knowledge base."""
    if isinstance(cond, str):
        if cond in registry.state:
            return registry.state[cond]
        raise PlanError(f"unknown fluent {cond!r} in a plan condition")
    if not isinstance(cond, dict) or "f" not in cond:
        raise PlanError(f"malformed plan condition {cond!r}")
    name, args = cond["f"], cond.get("args", [])
    if name == "not" and len(args) == 1:
        return fl_not(compile_condition(args[0], registry))
    if name in ("and", "or") and len(args) == 1 and isinstance(args[0], list):
        parts = [compile_condition(a, registry) for a in args[0]]
        return fl_and(parts) if name == "and" else fl_or(parts)
    if name in (">", "<", ">=", "=<") and len(args) == 2:
        return fl_compare(name, compile_condition(args[0], registry), float(args[1]))
    if name == "believed" and len(args) == 1:
        return registry.belief(str(args[0]))
    key = f"{name}({','.join(str(a) for a in args)})"
    if key in registry.state:
        return registry.state[key]
    raise PlanError(f"unknown fluent {key!r} in a plan condition")

