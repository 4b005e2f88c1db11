"""Failures of the plans: a kind from the knowledge base's table and the context.

A failure is raised inside a task, carried up the task tree, reported to Prolog as a
fact, and handled by the recover slot of the plans it passes through. The kinds are
declared once, in ``prolog/failure_kinds.pl`` (a user's ``--load`` file may add some);
``KnowledgeBase`` reads them when it starts (``declare_failure_kinds``), and from then
on a failure of another kind is refused here.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

_KINDS: tuple[str, ...] = ()


def declare_failure_kinds(kinds: list[str]) -> None:
    """The failure kinds of the knowledge base (one per process, as Prolog is)."""
    global _KINDS
    _KINDS = tuple(kinds)


def failure_kinds() -> tuple[str, ...]:
    """The failure kinds the knowledge base declared, in its table's order (empty before
    a KnowledgeBase is made)."""
    return _KINDS


@dataclass(frozen=True)
class Failure:
    """A plan failure: its kind and the context it arose in."""

    kind: str
    goal: str = ""
    designator: str = ""
    parameters: dict[str, Any] = field(default_factory=dict)
    time: float = 0.0

    def __post_init__(self) -> None:
        if _KINDS and self.kind not in _KINDS:
            raise ValueError(f"unknown failure kind {self.kind!r}; known: {', '.join(_KINDS)}")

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
