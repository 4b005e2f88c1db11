"""The geometric oracle the knowledge base calls through janus py_call.

Plain Python types in and out (floats, str, bool), so that janus converts them without
help. A question moves nothing but the robot: the kinematics put the arm joints they try
back themselves, and a question from another base pose puts the base back after it (a
PyBullet saveState of the whole kitchen costs more than the question).

The oracle asks the robot (`Reacher`), the camera (`Viewer`) and the scene; the wall time
of its answers goes to a callback (the simulator's `oracle_seconds`).
"""
from __future__ import annotations

import contextlib
import functools
import time
from collections.abc import Callable, Iterator
from typing import Any, Protocol, TypeVar

from .arm import ArmKinematics, grasp_orientation
from .navigation import FloorGrid
from .scene import Scene
from .values import Pose2D

Question = TypeVar("Question", bound=Callable[..., Any])


def _timed(question: Question) -> Question:
    """Count the wall time of an outermost question through `spent` (into the simulator's
    `oracle_seconds`: the executive measures its own reasoning without the oracle's kinematics)."""
    @functools.wraps(question)
    def ask(self: GeometryOracle, *args: Any, **kwargs: Any) -> Any:
        if self._asking:
            return question(self, *args, **kwargs)
        self._asking = True
        t0 = time.perf_counter()
        try:
            return question(self, *args, **kwargs)
        finally:
            self._asking = False
            self.spent(time.perf_counter() - t0)
    return ask  # type: ignore[return-value]


class Reacher(Protocol):
    """What the oracle needs of the robot: its arms' kinematics, its base, the floor plan."""

    kinematics: ArmKinematics

    def base_pose(self) -> Pose2D: ...

    def set_base(self, x: float, y: float, yaw: float, velocity: tuple[float, float, float]) -> None: ...

    def floor_grid(self) -> FloorGrid: ...


class Viewer(Protocol):
    """What the oracle needs of the camera."""

    def visible_point(self, point: tuple[float, float, float]) -> bool: ...


class GeometryOracle:
    """Reachability, free floor and visibility questions about the simulated kitchen."""

    def __init__(self, scene: Scene, robot: Reacher, camera: Viewer, spent: Callable[[float], None]) -> None:
        self.scene = scene
        self.robot = robot
        self.camera = camera
        self.spent = spent
        self._asking = False

    @_timed
    def reachable(self, arm: str, x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether the arm can put its grasp frame at (x, y, z) from the current base pose."""
        return self._solvable(arm, (x, y, z), grasp, collision_free=True)

    @_timed
    def within_reach(self, arm: str, x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether the arm can put its grasp frame at (x, y, z) from the current base pose
        if the fingers may touch what is there (a grip point: the hand closes on it), with
        the arm's other links clear of the furniture (a forearm against a cupboard's side
        wall stops the hand short of the grip)."""
        return self._solvable(arm, (x, y, z), grasp, collision_free=True, fingers_free=True)

    @_timed
    def reachable_from(self, arm: str, base_x: float, base_y: float, base_yaw: float,
                       x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether the target is reachable with the base at (base_x, base_y, base_yaw)."""
        return self._from_base((base_x, base_y, base_yaw), lambda: self.reachable(arm, x, y, z, grasp))

    @_timed
    def within_reach_from(self, arm: str, base_x: float, base_y: float, base_yaw: float,
                          x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether a grip point is within reach with the base at (base_x, base_y, base_yaw)."""
        return self._from_base((base_x, base_y, base_yaw), lambda: self.within_reach(arm, x, y, z, grasp))

    def _solvable(self, arm: str, point: tuple[float, float, float], grasp: str, collision_free: bool,
                  fingers_free: bool = False) -> bool:
        robot = self.robot
        if arm not in ("left", "right") or grasp not in ("top", "side"):
            return False
        yaw = robot.base_pose().yaw
        q = robot.kinematics.solve(arm, list(point), grasp_orientation(grasp, yaw), collision_free=collision_free,
                                   fingers_free=fingers_free)
        return q is not None

    def _from_base(self, base: tuple[float, float, float], question: Callable[[], bool]) -> bool:
        """A question asked with the base teleported to `base` (False where it cannot stand)."""
        if not self.base_pose_free(base[0], base[1]):
            return False
        with self._base_at(float(base[0]), float(base[1]), float(base[2])):
            return question()

    @contextlib.contextmanager
    def _base_at(self, x: float, y: float, yaw: float) -> Iterator[None]:
        """The robot's base teleported for a question, and back where it was, at rest, after it."""
        robot = self.robot
        here = robot.base_pose()
        robot.set_base(x, y, yaw, (0.0, 0.0, 0.0))
        try:
            yield
        finally:
            robot.set_base(*here, velocity=(0.0, 0.0, 0.0))

    @_timed
    def base_pose_free(self, x: float, y: float) -> bool:
        """Whether the base footprint at (x, y) is clear of furniture and obstacles."""
        return self.robot.floor_grid().free(float(x), float(y))

    @_timed
    def visible(self, x: float, y: float, z: float) -> bool:
        """Whether the camera, as it points now, sees the point unobstructed."""
        return self.camera.visible_point((float(x), float(y), float(z)))

    @_timed
    def handle_position(self, part: str) -> list[float]:
        """Where the handle of a door or drawer is now (for planning a grasp of it)."""
        return [float(v) for v in self.scene.handle_position(part)]
