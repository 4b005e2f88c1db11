"""Arm kinematics and motion: grasp orientations, IK, collision checks, joint trajectories.

IK is PyBullet's calculateInverseKinematics on the wrist link, refined by re-solving
from its own answer and verified by forward kinematics; a target it cannot meet within
1 cm and about 6 degrees is unreachable. Collisions are checked in python-fcl against a
copy of the scene that is brought up to date once a query (`collision_world`), and a
collision-free IK solution is kept until something in the scene moves. Every check that
teleports joints restores them before returning, so it can run between physics steps.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from . import b21_model as model
from .collision_world import ArmSolids, Query, RobotBody, Scene, Tolerances, clearance, compose
from .goals import GoalError
from .gripper import Hands
from .planner import rrt_connect
from .robot_model import ARMS, GRASP_OFFSET, RobotModel
from .values import LinkPose

POSITION_TOLERANCE = 0.01
# The arm must not touch fixed things (margin 0); fingers may press touch_depth into what
# they touched when a query began (the object about to be grasped, a door just let go), so
# that a motion can start in contact but not sweep through it, and the whole arm may brush
# loose things as deep. The whole-scene contact query this replaces kept 8 mm from
# everything, but it did not see things at rest while the robot rested too, and the plans
# were made with it: with an 8 mm margin here the cupboard path of a wet gripper finds no
# hand for its cup.
# A planned motion is first sought with the arm keeping arm_clearance from loose things
# (an edge is checked every 0.025 rad, which moves the hand up to about 2 cm) and what
# it holds keeping carry_clearance from them (see Query.clear_of_loose), and only where
# there is no such path with the tolerances above.
TOLERANCES = Tolerances(margin=0.0, touch_depth=0.005, held_depth=0.002, pressed_down=-0.7, carry_clearance=0.03,
                        arm_clearance=0.02)
CLEAR_ITERATIONS = 400
STEP_JUMP = 0.4  # rad: the most a joint may turn between two steps of a straight path
GOOD_CLEARANCE = 0.03
SOLUTIONS_KEPT = 4096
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

    def __init__(self, robot: RobotModel, obstacles: Callable[[], set[int]], hands: Hands,
                 rng: np.random.Generator) -> None:
        self.robot = robot
        self.client = robot.client
        self.obstacles = obstacles
        self.hands = hands
        self.rng = rng
        self.rest = [0.0] * len(robot.movable)
        self.ranges = [u - lo for lo, u in zip(robot.lower, robot.upper)]
        self.scene = Scene(robot.client, robot.body)
        self.body = RobotBody(robot.client, robot.body, robot.path)
        self.solids = {arm: ArmSolids(robot.client, robot.body, robot.path, robot.link_index, robot.arms[arm].links,
                                      robot.arms[arm].fingers, TOLERANCES) for arm in ARMS}
        self._query: Query | None = None
        self._solutions: dict[tuple, tuple[float, ...] | None] = {}

    def query(self, arm: str) -> Query:
        """The scene brought up to date for a query of `arm`: its held body apart, and the
        bodies its fingers touch now (and a door or drawer it holds) apart."""
        self.scene.sync(frozenset(self.obstacles()))
        grasp = self.hands.grasps.get(arm)
        held = self.hands.held_body(arm)
        touched = frozenset(self.hands.touching_bodies(arm) | ({grasp.body} if grasp is not None and held is None else set()))
        last = self._query
        if last is None or (last.version, last.held, last.touched_bodies) != (self.scene.version, held, touched):
            self._query = Query(self.scene, held, touched, TOLERANCES, self.body.manager)
        self.body.place()
        return self._query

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
              randoms: int = 3, fingers_free: bool = False) -> tuple[float, ...] | None:
        """Joint angles that put the grasp frame at the pose, or None; joints are restored.

        Without collision checking, the solution nearest `seed` (or the current angles).
        With it, IK starts from the seed, from preset arm shapes (elbow out, in, down) and
        from a few random angles; of the accurate, collision-free solutions the one with
        the most clearance from the furniture wins, or the first (nearest the seed) with
        GOOD_CLEARANCE. With `fingers_free` (a grip point: the fingers close on what is
        there, whatever they touch) only the arm's other links are checked, against the
        fixed things, and the first such solution wins. A collision-free answer is kept for
        the same question until the scene changes.
        """
        robot = self.robot
        arm_idx = robot.arms[arm]
        saved = robot.joint_positions(arm_idx.joints)
        velocities = robot.joint_velocities(arm_idx.joints)
        first = tuple(seed) if seed is not None else saved
        try:
            if not collision_free:
                return self._converge(arm, first, position, orientation)
            query = self.query(arm)
            # The random starts are drawn whether or not the answer is kept, so that a kept
            # answer leaves the random numbers of everything after it as they were.
            randomised = [tuple(self.rng.uniform(arm_idx.lower, arm_idx.upper)) for _ in range(randoms)]
            key = (self._question(arm, first, query), tuple(position), tuple(orientation), randoms, fingers_free)
            if key in self._solutions:
                return self._solutions[key]
            starts = [first, *self._elbow_seeds(arm, position, orientation), *SEEDS, *randomised]
            best, best_clearance = None, -1.0
            for start in starts:
                q = self._converge(arm, start, position, orientation)
                if q is None:
                    continue
                if fingers_free:
                    self.solids[arm].place()
                    if query.links_colliding(self.solids[arm]):
                        continue
                    best = q
                    break
                if self._colliding(arm, query):
                    continue
                clear = clearance(self.scene, self.solids[arm], TOLERANCES.margin)
                if clear > best_clearance + 1e-3:
                    best, best_clearance = q, clear
                if best_clearance >= GOOD_CLEARANCE:
                    break
            if len(self._solutions) >= SOLUTIONS_KEPT:
                self._solutions.clear()
            self._solutions[key] = best
            return best
        finally:
            robot.set_arm(arm, saved, velocities)

    def _question(self, arm: str, first: Sequence[float], query: Query) -> tuple:
        """What a collision-free IK answer depends on besides its target: the arm and its
        first start, the robot's base and fingers, what the hand holds and touches, and the
        scene's version."""
        base = p.getBasePositionAndOrientation(self.robot.body, physicsClientId=self.client)
        fingers = self.robot.joint_positions(self.robot.arms[arm].fingers)
        grasp = self.hands.grasps.get(arm)
        return (arm, query.version, query.held, query.touched_bodies, tuple(round(q, 6) for q in first), base,
                tuple(round(f, 5) for f in fingers), None if grasp is None else grasp.relative)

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
                solution = self._near_solution(arm, point, orientation(k / count), q)
            if solution is None:
                return None
            q = solution
            out.append(np.array(q))
        return out

    def _near_solution(self, arm: str, position: Sequence[float], orientation: Sequence[float],
                       q: Sequence[float]) -> tuple[float, ...] | None:
        """IK for a step of a straight path that did not converge from the step before
        (near the arm's full stretch the iteration creeps): started from the two-link
        elbow solutions instead, and taken only where no joint jumps by more than
        STEP_JUMP from `q`, so that the path stays a path. Joints are restored."""
        robot = self.robot
        arm_idx = robot.arms[arm]
        saved = robot.joint_positions(arm_idx.joints)
        velocities = robot.joint_velocities(arm_idx.joints)
        try:
            for start in self._elbow_seeds(arm, position, orientation):
                solution = self._converge(arm, start, position, orientation)
                if solution is not None and max(abs(a - b) for a, b in zip(solution, q)) <= STEP_JUMP:
                    return solution
            return None
        finally:
            robot.set_arm(arm, saved, velocities)

    def _colliding(self, arm: str, query: Query, clear: bool = False) -> bool:
        """True if the arm (at its current teleported joints) or what it holds hits something
        (the tolerances are `TOLERANCES`, see collision_world); with `clear`, also where
        the arm touches a loose thing or what it holds comes closer to one than the carry
        clearance."""
        grasp = self.hands.grasps.get(arm)
        carrying = grasp is not None and query.held == grasp.body
        wrist = self.solids[arm].place(self.robot.arms[arm].wrist if carrying else None)
        if query.arm_colliding(self.solids[arm]):
            return True
        carried = compose(wrist, LinkPose(*grasp.relative)) if carrying and wrist is not None else None
        if carried is not None and query.held_colliding(carried):
            return True
        return clear and not query.clear_of_loose(self.solids[arm], carried)

    def config_valid(self, arm: str, clear: bool = False, query: Query | None = None) -> Callable[[np.ndarray], bool]:
        """A validity test of arm configurations for the planner (restores nothing itself),
        against `query` or the scene brought up to date now."""
        query = query if query is not None else self.query(arm)

        def valid(q: np.ndarray) -> bool:
            self.robot.set_arm(arm, q)
            return not self._colliding(arm, query, clear)
        return valid

    def plan(self, arm: str, goal: Sequence[float]) -> list[np.ndarray] | None:
        """A collision-free joint path from the current angles to goal, clear of loose
        things where there is one (`Query.clear_of_loose`); joints are restored."""
        robot = self.robot
        arm_idx = robot.arms[arm]
        saved = robot.joint_positions(arm_idx.joints)
        velocities = robot.joint_velocities(arm_idx.joints)
        try:
            query = self.query(arm)
            clear = self.config_valid(arm, clear=True, query=query)
            path = None
            if clear(np.asarray(saved, float)) and clear(np.asarray(goal, float)):
                path = rrt_connect(saved, goal, arm_idx.lower, arm_idx.upper, clear, self.rng,
                                   max_iterations=CLEAR_ITERATIONS)
            return path if path is not None else rrt_connect(saved, goal, arm_idx.lower, arm_idx.upper,
                                                             self.config_valid(arm, query=query), self.rng)
        finally:
            robot.set_arm(arm, saved, velocities)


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
