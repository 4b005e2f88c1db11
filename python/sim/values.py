"""Plain values that cross the simulator's boundary: poses, robot state, percepts, faults.

All are frozen dataclasses or named tuples, cheap to build every control tick and safe to
hand to the executive and, as dicts, to Prolog.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple


class Pose2D(NamedTuple):
    """A base pose on the floor."""

    x: float
    y: float
    yaw: float


class Pose(NamedTuple):
    """An object pose as perceived: position of the body frame and its yaw."""

    x: float
    y: float
    z: float
    yaw: float


class CameraState(NamedTuple):
    """Pan and tilt in radians, zoom as a factor (1 is the widest view)."""

    pan: float
    tilt: float
    zoom: float


class LinkPose(NamedTuple):
    """World pose of a link, the part of getLinkState the controllers use."""

    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]


class PoseNoise(NamedTuple):
    """The standard deviations of the Gaussian noise on a percept's position (m, each
    axis) and yaw (rad)."""

    position_m: float
    yaw_rad: float


class ContactPoint(NamedTuple):
    """The fields of a pybullet contact point the simulator reads (contacts.py makes
    them from PyBullet's tuples): the link of body A in contact, body B and its link,
    the distance (negative: penetration, m) and the normal force (N)."""

    link_a: int
    body_b: int
    link_b: int
    distance: float
    normal_force: float


@dataclass(frozen=True)
class RobotState:
    """What the robot knows about itself at one instant (the paper's Player state)."""

    time: float
    base: Pose2D
    base_velocity: tuple[float, float, float]
    base_moving: bool
    joints: dict[str, tuple[float, ...]]
    arm_moving: dict[str, bool]
    fingers: dict[str, float]
    touch: dict[str, tuple[bool, bool]]
    camera: CameraState
    hands: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    idle: dict[str, bool] = field(default_factory=dict)
    wet: dict[str, bool] = field(default_factory=dict)


@dataclass(frozen=True)
class Percept:
    """One thing the camera sees: its type, noisy pose, visible properties.

    `name` is set only for furniture parts and devices of the semantic map (doors, the
    drawer, tap, hot plate); objects come without identity, the KB associates them.
    """

    type: str
    pose: Pose
    properties: dict[str, Any]
    name: str | None = None

    def as_dict(self) -> dict[str, Any]:
        """A janus-friendly dict (for belief_percepts/3)."""
        return {"type": self.type, "pose": list(self.pose), "properties": dict(self.properties),
                "name": self.name if self.name is not None else "none"}


@dataclass(frozen=True)
class InjectedFault:
    """A fault the simulator injected, so that a trial can report what it faced."""

    kind: str
    time: float
    detail: dict[str, Any]
