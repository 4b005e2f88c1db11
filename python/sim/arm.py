"""Arm kinematics and motion: grasp orientations, IK, collision checks, joint trajectories.

IK is PyBullet's calculateInverseKinematics on the wrist link, refined by re-solving
from its own answer and verified by forward kinematics; a target it cannot meet within
1 cm and about 6 degrees is unreachable. Every check that teleports joints restores them
before returning, so it can run between physics steps.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pybullet as p

from . import b21_model as model
from .goals import GoalError
from .planner import rrt_connect
from .robot_model import GRASP_OFFSET, RobotModel

if TYPE_CHECKING:
    from .gripper import Hands

POSITION_TOLERANCE = 0.01
MARGIN = 0.008
TOUCH_DEPTH = 0.005  # how far fingers may press into what they touched when a check began
GOOD_CLEARANCE = 0.03
ANGLE_TOLERANCE = 0.1
IDLE = model.IDLE
SEEDS = ((0.0, -0.4, 0.0, 1.8, 0.0, -1.4, 0.0), (0.0, 0.0, 1.57, 1.2, 0.0, 0.0, 0.0), (0.0, 0.0, -1.57, 1.2, 0.0, 0.0, 0.0),
         (0.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0), (0.0, 0.6, 1.57, 1.5, 0.0, 0.0, 0.0))


def grasp_orientation(grasp: str, yaw: float) -> tuple[float, float, float, float]:
    """The grasp frame orientation: x the approach direction, y the closing axis.

    "top": approach straight down, the back of the hand towards `yaw`.
    "side": approach horizontally along `yaw`, palm vertical.
    Either way the closing axis is horizontal, perpendicular to `yaw`.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    y_axis = np.array([-s, c, 0.0])
    if grasp == "top":
        x_axis = np.array([0.0, 0.0, -1.0])
    elif grasp == "side":
        x_axis = np.array([c, s, 0.0])
    else:
        raise GoalError("location_unreachable", reason="unknown grasp", grasp=grasp)
    z_axis = np.cross(x_axis, y_axis)
    m = np.stack([x_axis, y_axis, z_axis], axis=1)
    return _quaternion(m)


def hand_yaw(grasp: str, orientation: Sequence[float]) -> float:
    """The `yaw` of a grasp frame orientation: its approach direction ("side") or the
    normal of its closing axis ("top"), projected on the floor."""
    m = np.array(p.getMatrixFromQuaternion(orientation)).reshape(3, 3)
    if grasp == "side":
        return math.atan2(m[1, 0], m[0, 0])
    return math.atan2(-m[0, 1], m[1, 1])


def _quaternion(m: np.ndarray) -> tuple[float, float, float, float]:
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 0.5 / math.sqrt(trace + 1.0)
        q = (0.25 / s, (m[2, 1] - m[1, 2]) * s, (m[0, 2] - m[2, 0]) * s, (m[1, 0] - m[0, 1]) * s)
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = ((m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s)
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = ((m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = ((m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s)
    w, x, y, z = q
    return (x, y, z, w)


def orientation_error(a: Sequence[float], b: Sequence[float]) -> float:
    """The rotation angle between two quaternions."""
    dot = abs(sum(x * y for x, y in zip(a, b)))
    return 2.0 * math.acos(min(1.0, dot))


class ArmKinematics:
    """IK and collision checks for both arms of one robot."""

    def __init__(self, robot: RobotModel, obstacles: Callable[[], set[int]], hands: "Hands",
                 rng: np.random.Generator) -> None:
        self.robot = robot
        self.client = robot.client
        self.obstacles = obstacles
        self.hands = hands
        self.rng = rng
        self.rest = [0.0] * len(robot.movable)
        self.ranges = [u - lo for lo, u in zip(robot.lower, robot.upper)]

    def _solve_once(self, arm: str, position: Sequence[float], orientation: Sequence[float],
                    rest: Sequence[float]) -> tuple[float, ...]:
        robot = self.robot
        index = {j: k for k, j in enumerate(robot.movable)}
        rest_poses = list(self.rest)
        for j, q in zip(robot.arms[arm].joints, rest):
            rest_poses[index[j]] = q
        wrist_pos, wrist_orn = p.multiplyTransforms(position, orientation, [-GRASP_OFFSET[0], 0, 0], [0, 0, 0, 1],
                                                    physicsClientId=self.client)
        solution = p.calculateInverseKinematics(
            robot.body, robot.arms[arm].wrist, wrist_pos, wrist_orn, lowerLimits=robot.lower,
            upperLimits=robot.upper, jointRanges=self.ranges, restPoses=rest_poses, maxNumIterations=60,
            residualThreshold=1e-4, physicsClientId=self.client)
        arm_idx = robot.arms[arm]
        return tuple(min(max(solution[index[j]], lo), hi) for j, lo, hi in zip(arm_idx.joints, arm_idx.lower, arm_idx.upper))

    def _converge(self, arm: str, start: Sequence[float], position: Sequence[float],
                  orientation: Sequence[float]) -> tuple[float, ...] | None:
        """Iterate IK from `start` (also the null-space rest pose); None if it misses."""
        robot = self.robot
        robot.set_arm(arm, start)
        q = tuple(start)
        for _ in range(8):
            q = self._solve_once(arm, position, orientation, start)
            robot.set_arm(arm, q)
            pose = robot.grasp_pose(arm)
            if (math.dist(pose.position, position) < POSITION_TOLERANCE / 4
                    and orientation_error(pose.orientation, orientation) < ANGLE_TOLERANCE / 4):
                return q
        pose = robot.grasp_pose(arm)
        if (math.dist(pose.position, position) > POSITION_TOLERANCE
                or orientation_error(pose.orientation, orientation) > ANGLE_TOLERANCE):
            return None
        return q

    def _clearance(self, arm: str) -> float:
        """Smallest distance (up to 0.1 m) from the arm's links to the static bodies."""
        best = 0.1
        for body in self.obstacles():
            for c in p.getClosestPoints(self.robot.body, body, 0.1, physicsClientId=self.client):
                if c[3] in self.robot.arms[arm].links:
                    best = min(best, c[8])
        return best

    def _elbow_seeds(self, arm: str, position: Sequence[float],
                     orientation: Sequence[float]) -> list[tuple[float, ...]]:
        """Two-link (elbow up and down) solutions in the vertical plane through the wrist point.

        The shoulder pans towards the wrist point, lift and elbow put the wrist there, and the
        wrist pitch levels the hand (side grasp) or points it down (top grasp); IK refines.
        """
        robot = self.robot
        joints = robot.arms[arm].joints
        shoulder = p.getLinkState(robot.body, joints[0], computeForwardKinematics=True, physicsClientId=self.client)
        wrist, _ = p.multiplyTransforms(position, orientation, [-GRASP_OFFSET[0], 0, 0], [0, 0, 0, 1],
                                        physicsClientId=self.client)
        base = p.getBasePositionAndOrientation(robot.body, physicsClientId=self.client)[1]
        rel, _ = p.multiplyTransforms(*p.invertTransform(shoulder[4], base, physicsClientId=self.client),
                                      wrist, (0, 0, 0, 1), physicsClientId=self.client)
        h, drop = math.hypot(rel[0], rel[1]), -rel[2]
        reach = min(math.hypot(h, drop), model.UPPER_ARM + model.FOREARM - 1e-3)
        bend = math.acos(max(-1.0, min(1.0, (reach ** 2 - model.UPPER_ARM ** 2 - model.FOREARM ** 2)
                                       / (2 * model.UPPER_ARM * model.FOREARM))))
        down = np.array(p.getMatrixFromQuaternion(orientation)).reshape(3, 3)[2, 0] < -0.7
        pan = math.atan2(rel[1], rel[0])
        out = []
        for elbow in (bend, -bend):
            lift = math.atan2(drop, h) - math.atan2(model.FOREARM * math.sin(elbow),
                                                   model.UPPER_ARM + model.FOREARM * math.cos(elbow))
            pitch = (math.pi / 2 if down else 0.0) - lift - elbow
            q = (pan, lift, 0.0, elbow, 0.0, pitch, 0.0)
            out.append(tuple(min(max(v, lo), hi) for v, lo, hi in zip(q, robot.arms[arm].lower, robot.arms[arm].upper)))
        return out

    def solve(self, arm: str, position: Sequence[float], orientation: Sequence[float],
              seed: Sequence[float] | None = None, collision_free: bool = True,
              randoms: int = 3) -> tuple[float, ...] | None:
        """Joint angles that put the grasp frame at the pose, or None; joints are restored.

        Without collision checking, the solution nearest `seed` (or the current angles).
        With it, IK starts from the seed, from preset arm shapes (elbow out, in, down) and
        from a few random angles; of the accurate, collision-free solutions the one with
        the most clearance from the furniture wins, or the first (nearest the seed) with GOOD_CLEARANCE.
        """
        robot = self.robot
        arm_idx = robot.arms[arm]
        saved = robot.joint_positions(arm_idx.joints)
        velocities = robot.joint_velocities(arm_idx.joints)
        first = tuple(seed) if seed is not None else saved
        try:
            if not collision_free:
                return self._converge(arm, first, position, orientation)
            touched = self.hands.touching_bodies(arm)
            starts = [first, *self._elbow_seeds(arm, position, orientation), *SEEDS, *(tuple(self.rng.uniform(arm_idx.lower, arm_idx.upper)) for _ in range(randoms))]
            best, best_clearance = None, -1.0
            for start in starts:
                q = self._converge(arm, start, position, orientation)
                if q is None or self._colliding(arm, touched):
                    continue
                clearance = self._clearance(arm)
                if clearance > best_clearance + 1e-3:
                    best, best_clearance = q, clearance
                if best_clearance >= GOOD_CLEARANCE:
                    break
            return best
        finally:
            for j, q0, v0 in zip(arm_idx.joints, saved, velocities):
                p.resetJointState(robot.body, j, q0, v0, physicsClientId=self.client)

    def cartesian(self, arm: str, start: Sequence[float], goal: Sequence[float],
                  orientation: Callable[[float], Sequence[float]], seed: Sequence[float],
                  step: float = 0.03, turn_step: float = 0.1) -> list[np.ndarray] | None:
        """Joint waypoints that move the grasp frame along a straight line, or None.

        `orientation(t)` is the grasp orientation at the fraction t of the line, so that the
        hand can turn on the way (a door handle's arc); a step is at most `step` metres and
        `turn_step` radians.
        """
        turn = orientation_error(orientation(0.0), orientation(1.0))
        count = max(1, int(math.ceil(math.dist(start, goal) / step)), int(math.ceil(turn / turn_step)))
        out, q = [], tuple(seed)
        for k in range(1, count + 1):
            point = [a + (b - a) * k / count for a, b in zip(start, goal)]
            solution = self.solve(arm, point, orientation(k / count), seed=q, collision_free=False)
            if solution is None:
                return None
            q = solution
            out.append(np.array(q))
        return out

    def _colliding(self, arm: str, touched: set[int]) -> bool:
        """True if the arm (at its current teleported joints) or what it holds hits an obstacle.

        The fingers may touch `touched` (what they touched before the check began: the object
        about to be grasped, a door just let go) up to TOUCH_DEPTH deep, so that a motion can
        start in contact but not sweep through it; every other link must keep clear of it."""
        held = self.hands.held_body(arm)
        moved = self.hands.place_held(arm) if held is not None else None
        try:
            p.performCollisionDetection(physicsClientId=self.client)
            links, fingers = self.robot.arms[arm].links, self.robot.arms[arm].fingers
            for c in p.getContactPoints(bodyA=self.robot.body, physicsClientId=self.client):
                if c[3] not in links or c[2] in (held, self.robot.body) or c[8] >= MARGIN:
                    continue
                if not (c[3] in fingers and c[2] in touched and c[8] > -TOUCH_DEPTH):
                    return True
            if held is not None:
                for c in p.getContactPoints(bodyA=held, physicsClientId=self.client):
                    if c[2] not in (self.robot.body, held) and c[8] < -0.002 and not self._supporting(c):
                        return True
            return False
        finally:
            if moved is not None:
                self.hands.restore_held(arm, moved)

    @staticmethod
    def _supporting(contact: tuple) -> bool:
        """A contact that pushes a held object up (it still stands where it was picked)."""
        return contact[7][2] < -0.7

    def config_valid(self, arm: str) -> Callable[[np.ndarray], bool]:
        """A validity test of arm configurations for the planner (restores nothing itself)."""
        touched = self.hands.touching_bodies(arm)

        def valid(q: np.ndarray) -> bool:
            self.robot.set_arm(arm, q)
            return not self._colliding(arm, touched)
        return valid

    def plan(self, arm: str, goal: Sequence[float]) -> list[np.ndarray] | None:
        """A collision-free joint path from the current angles to goal; joints are restored."""
        robot = self.robot
        arm_idx = robot.arms[arm]
        saved = robot.joint_positions(arm_idx.joints)
        velocities = robot.joint_velocities(arm_idx.joints)
        try:
            return rrt_connect(saved, goal, arm_idx.lower, arm_idx.upper, self.config_valid(arm), self.rng)
        finally:
            for j, q0, v0 in zip(arm_idx.joints, saved, velocities):
                p.resetJointState(robot.body, j, q0, v0, physicsClientId=self.client)


@dataclass
class ArmMotion:
    """A joint trajectory being followed: waypoints, speed, progress."""

    arm: str
    waypoints: list[np.ndarray]
    max_vel: float
    segment: int = 0
    elapsed: float = 0.0
    settle: float = 0.0
    lag: float = 0.0
    durations: list[float] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.durations = [max(float(np.max(np.abs(b - a))) / self.max_vel, 1e-3)
                          for a, b in zip(self.waypoints, self.waypoints[1:])]

    def target(self, dt: float) -> tuple[np.ndarray, bool]:
        """Advance by dt; the interpolated target and whether the last waypoint is reached."""
        if self.segment >= len(self.durations):
            return self.waypoints[-1], True
        self.elapsed += dt
        while self.segment < len(self.durations) and self.elapsed >= self.durations[self.segment]:
            self.elapsed -= self.durations[self.segment]
            self.segment += 1
        if self.segment >= len(self.durations):
            return self.waypoints[-1], True
        a, b = self.waypoints[self.segment], self.waypoints[self.segment + 1]
        t = self.elapsed / self.durations[self.segment]
        t = t * t * (3 - 2 * t)
        return a + (b - a) * t, False


def drive_arm(robot: RobotModel, arm: str, target: np.ndarray, force: float = 300.0) -> None:
    """Send position targets to an arm's joint motors."""
    joints = robot.arms[arm].joints
    p.setJointMotorControlArray(robot.body, joints, p.POSITION_CONTROL, targetPositions=list(target),
                                forces=[force] * len(joints), positionGains=[0.6] * len(joints), velocityGains=[1.0] * len(joints),
                                physicsClientId=robot.client)
