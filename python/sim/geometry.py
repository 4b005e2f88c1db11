"""The geometric oracle the knowledge base calls through janus py_call.

Plain Python types in and out (floats, str, bool), so that janus converts them without
help. Every question that moves the robot does so inside a saved-and-restored state.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from .arm import grasp_orientation

if TYPE_CHECKING:
    from .sim import Sim


class GeometryOracle:
    """Reachability, free floor and visibility questions about the simulated kitchen."""

    def __init__(self, sim: Sim) -> None:
        self.sim = sim

    def reachable(self, arm: str, x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether the arm can put its grasp frame at (x, y, z) from the current base pose."""
        robot = self.sim.robot
        if arm not in ("left", "right") or grasp not in ("top", "side"):
            return False
        yaw = robot.base_pose().yaw
        with self.sim.saved_state():
            q = robot.kinematics.solve(arm, [x, y, z], grasp_orientation(grasp, yaw), collision_free=True)
        return q is not None

    def within_reach(self, arm: str, x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether the arm can put its grasp frame at (x, y, z) from the current base pose
        if the hand may touch what is there (a grip point: the hand closes on it)."""
        robot = self.sim.robot
        if arm not in ("left", "right") or grasp not in ("top", "side"):
            return False
        yaw = robot.base_pose().yaw
        with self.sim.saved_state():
            q = robot.kinematics.solve(arm, [x, y, z], grasp_orientation(grasp, yaw), collision_free=False)
        return q is not None

    def reachable_from(self, arm: str, base_x: float, base_y: float, base_yaw: float,
                       x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether the target is reachable with the base at (base_x, base_y, base_yaw)."""
        robot = self.sim.robot
        if not self.base_pose_free(base_x, base_y):
            return False
        with self.sim.saved_state():
            robot.set_base(float(base_x), float(base_y), float(base_yaw), (0.0, 0.0, 0.0))
            return self.reachable(arm, x, y, z, grasp)

    def within_reach_from(self, arm: str, base_x: float, base_y: float, base_yaw: float,
                          x: float, y: float, z: float, grasp: str = "top") -> bool:
        """Whether a grip point is within reach with the base at (base_x, base_y, base_yaw)."""
        robot = self.sim.robot
        if not self.base_pose_free(base_x, base_y):
            return False
        with self.sim.saved_state():
            robot.set_base(float(base_x), float(base_y), float(base_yaw), (0.0, 0.0, 0.0))
            return self.within_reach(arm, x, y, z, grasp)

    def base_pose_free(self, x: float, y: float) -> bool:
        """Whether the base footprint at (x, y) is clear of furniture and obstacles."""
        return self.sim.robot.floor_grid().free(float(x), float(y))

    def visible(self, x: float, y: float, z: float) -> bool:
        """Whether the camera, as it points now, sees the point unobstructed."""
        return self.sim.camera.visible_point((float(x), float(y), float(z)))

    def handle_position(self, part: str) -> list[float]:
        """Where the handle of a door or drawer is now (for planning a grasp of it)."""
        return [float(v) for v in self.sim.handle_position(part)]
