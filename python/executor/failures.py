"""The failure taxonomy of the plans: the eight kinds the paper monitors.

A failure is raised inside a task, carried up the task tree, reported to Prolog as a
fact, and handled by the recover slot of the plans it passes through.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

FAILURE_KINDS: tuple[str, ...] = (
    "entity_lost",
    "grip_failure",
    "object_not_found",
    "location_unreachable",
    "navigation_blocked",
    "container_stuck",
    "location_occupied",
    "hand_unavailable",
)


@dataclass(frozen=True)
class Failure:
    """A plan failure: its kind and the context it arose in."""

    kind: str
    goal: str = ""
    designator: str = ""
    parameters: dict[str, Any] = field(default_factory=dict)
    time: float = 0.0

    def __post_init__(self) -> None:
        if self.kind not in FAILURE_KINDS:
            raise ValueError(f"unknown failure kind {self.kind!r}; known: {', '.join(FAILURE_KINDS)}")

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "goal": self.goal, "designator": self.designator,
                "parameters": dict(self.parameters), "time": round(self.time, 6)}


class PlanFailure(Exception):
    """Raised when a plan (or a task of it) fails with a Failure."""

    def __init__(self, failure: Failure) -> None:
        super().__init__(f"{failure.kind} in {failure.goal or 'plan'}")
        self.failure = failure


class PlanError(Exception):
    """A plan term or goal that the executive cannot interpret: bad input, not a failure."""
