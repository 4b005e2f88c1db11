"""Goal handles: the outcome of a basic goal as the executive sees it.

A basic goal runs while `Sim.step` is called and ends in success or in a failure; there
is no third way out. The kinds a failure may have are the knowledge base's
(`prolog/failure_kinds.pl`); the executive refuses a failure of a kind not declared there.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any, Callable


class GoalStatus(enum.Enum):
    """The state of a basic goal."""

    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


@dataclass(frozen=True)
class Failure:
    """Why a goal failed: its kind (a failure kind of the knowledge base) and a detail dict
    (reason, values)."""

    kind: str
    detail: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class GoalKind:
    """A basic goal the robot runs: the controller that does it (called with the robot
    and the parameter dict), the parameters it reads, and the channel it occupies:
    ``base``, ``camera``, ``arm`` (the arm its ``arm`` parameter names, both arms for
    ``both``), ``both_arms`` or ``hand`` (the hand its ``hand`` parameter names). The
    executive holds these to the knowledge base's table (prolog/robot_interface.pl)."""

    controller: Callable[..., Any]
    params: tuple[str, ...]
    channel: str

    def channels(self, params: dict[str, Any]) -> list[str]:
        """The channels a call with ``params`` occupies."""
        if self.channel == "both_arms" or (self.channel == "arm" and params.get("arm") == "both"):
            return ["arm:left", "arm:right"]
        if self.channel in ("arm", "hand"):
            return [f"{self.channel}:{params.get(self.channel)}"]
        return [self.channel]


class GoalError(Exception):
    """Raised inside a controller to end its goal with a failure."""

    def __init__(self, kind: str, **detail: Any) -> None:
        super().__init__(kind, detail)
        self.failure = Failure(kind, detail)


class GoalHandle:
    """The executive's view of one running basic goal."""

    def __init__(self, name: str, params: dict[str, Any], started: float) -> None:
        self.name = name
        self.params = params
        self.started = started
        self.ended: float | None = None
        self.status = GoalStatus.RUNNING
        self.failure: Failure | None = None
        self.result: dict[str, Any] = {}
        self.cancelled = False

    @property
    def done(self) -> bool:
        """True once the goal succeeded or failed."""
        return self.status is not GoalStatus.RUNNING

    def succeed(self, time: float, **result: Any) -> None:
        """End the goal successfully with a result dict."""
        if not self.done:
            self.status, self.ended = GoalStatus.SUCCEEDED, time
            self.result.update(result)

    def fail(self, time: float, failure: Failure) -> None:
        """End the goal with a failure."""
        if not self.done:
            self.status, self.ended, self.failure = GoalStatus.FAILED, time, failure

    def cancel(self) -> None:
        """Stop the goal where it is; at the next tick (or when a new goal claims its
        channel first) it ends as succeeded with result cancelled=True."""
        self.cancelled = True

    def __repr__(self) -> str:
        tail = f" {self.failure.kind}" if self.failure else ""
        return f"<GoalHandle {self.name} {self.status.value}{tail}>"
