"""Arm, gripper, camera and drying goals: each a controller ticked once a physics step.

A controller's `tick(dt)` returns True when its goal is achieved and raises GoalError to
end it with a failure; `result()` gives the result dict. Targets are checked when the goal
starts (IK, joint limits, planning), so an unreachable target fails at once instead of
moving the arm somewhere else. They drive the robot through `Manipulator`, what they
need of it (robot.Robot).
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from .arm import IDLE, ArmKinematics, ArmMotion, drive_arm, grasp_orientation, hand_yaw
from .contacts import contact_points
from .goals import GoalError
from .gripper import Hands
from .robot_model import RobotModel
from .values import CameraState, Pose2D

SETTLE_TOLERANCE = 0.03
LAG_TOLERANCE = 0.15
COMPLIANT_SETTLE = 0.3   # both wrists turning a thing held in both hands
COMPLIANT_LAG = 0.4
STUCK_S = 0.6
WRIST_JOINTS = {"pitch": -2, "roll": -1}   # indices in an arm's joints (b21_model.ARM_JOINTS)


class Manipulator(Protocol):
    """What the arm, gripper, camera and drying goals need of the robot: its body and
    kinematics, its hands, the furniture it may not hold, and the camera's drive."""

    model: RobotModel
    kinematics: ArmKinematics
    hands: Hands
    static_bodies: set[int]
    zoom: float

    def arm_param(self, params: dict[str, Any], key: str = ...) -> str: ...

    def base_pose(self) -> Pose2D: ...

    def body_name(self, body: int) -> str: ...

    def grasp(self, hand: str, body: int, link: int) -> str: ...

    def camera_limits(self) -> dict[str, tuple[float, float]]: ...

    def drive_camera(self, pan: float, tilt: float) -> None: ...

    def camera_state(self) -> CameraState: ...


def _limits_ok(lower: tuple[float, ...], upper: tuple[float, ...], angles: list[float]) -> bool:
    return all(lo - 1e-6 <= q <= hi + 1e-6 for q, lo, hi in zip(angles, lower, upper))


def _turning(grasp: str, start_yaw: float, end_yaw: float) -> Callable[[float], tuple[float, ...]]:
    """The grasp orientation along a leg that turns the hand from one yaw to another (shortest way)."""
    turn = math.remainder(end_yaw - start_yaw, 2 * math.pi)
    return lambda t: grasp_orientation(grasp, start_yaw + turn * t)


class ArmGoal:
    """Move one arm through joint-space waypoints (from angles, a pose via IK, or a plan)."""

    def __init__(self, robot: Manipulator, arm: str, waypoints: list[np.ndarray], max_vel: float, planned: bool) -> None:
        self.robot, self.arm = robot, arm
        self.motion = ArmMotion(arm, waypoints, max_vel)
        self.planned = planned
        # How far (rad, any joint) the arm may lag behind its target before it counts as
        # blocked, and lie off its last waypoint when it has settled.
        self.lag_tolerance, self.settle_tolerance = LAG_TOLERANCE, SETTLE_TOLERANCE
        self.moved = float(sum(np.max(np.abs(b - a)) for a, b in zip(waypoints, waypoints[1:])))

    @classmethod
    def joints(cls, robot: Manipulator, params: dict[str, Any]) -> ArmGoal:
        arm = robot.arm_param(params)
        angles = params.get("angles")
        if angles == "idle":
            angles = list(IDLE)
        idx = robot.model.arms[arm]
        if not isinstance(angles, (list, tuple)) or len(angles) != len(idx.joints):
            raise GoalError("location_unreachable", reason=f"angles must be 'idle' or {len(idx.joints)} numbers")
        angles = [float(a) for a in angles]
        if not _limits_ok(idx.lower, idx.upper, angles):
            raise GoalError("location_unreachable", reason="angles outside the joint limits", angles=angles)
        current = np.array(robot.model.joint_positions(idx.joints))
        if not params.get("planned"):
            return cls(robot, arm, [current, np.array(angles)], float(params.get("max_vel", 1.0)), False)
        path = robot.kinematics.plan(arm, angles)
        if path is None:
            raise GoalError("location_unreachable", reason="no collision-free arm path", angles=angles)
        return cls(robot, arm, path, float(params.get("max_vel", 1.0)), True)

    @classmethod
    def wrist(cls, robot: Manipulator, params: dict[str, Any]) -> ArmGoal:
        """The wrist's roll (or, with joint "pitch", its pitch) to an angle or by a turn."""
        arm = robot.arm_param(params)
        idx = robot.model.arms[arm]
        joint = WRIST_JOINTS.get(str(params.get("joint", "roll")))
        if joint is None:
            raise GoalError("location_unreachable", reason="the wrist joint is roll or pitch", joint=params.get("joint"))
        current = np.array(robot.model.joint_positions(idx.joints))
        target = current.copy()
        target[joint] = current[joint] + float(params["by"]) if "by" in params else float(params["angle"])
        if not idx.lower[joint] <= target[joint] <= idx.upper[joint]:
            raise GoalError("location_unreachable", reason="wrist angle outside its limits", angle=target[joint])
        return cls(robot, arm, [current, target], float(params.get("max_vel", 1.5)), False)

    @classmethod
    def wrists(cls, robot: Manipulator, params: dict[str, Any]) -> ArmGoal | ArmsGoal:
        """A wrist turn of one arm, or of both together (`arm: both`), as one goal."""
        if params.get("arm") != "both":
            return cls.wrist(robot, params)
        goal = ArmsGoal(robot, {"left": params, "right": params}, make=cls.wrist)
        # Two wrists turning one held thing are not quite parallel: the grip lets neither
        # reach its own target exactly, so both are allowed to lag and settle off it.
        for arm_goal in goal.goals.values():
            arm_goal.lag_tolerance, arm_goal.settle_tolerance = COMPLIANT_LAG, COMPLIANT_SETTLE
        return goal

    @classmethod
    def pose(cls, robot: Manipulator, params: dict[str, Any]) -> ArmGoal:
        arm = robot.arm_param(params)
        position = [float(v) for v in params["position"]]
        grasp = str(params.get("grasp", "top"))
        _, _, base_yaw = robot.base_pose()
        yaw = float(params["yaw"]) if params.get("yaw") is not None else base_yaw
        planned = bool(params.get("planned", not params.get("via")))
        if planned and params.get("via"):
            raise GoalError("location_unreachable", reason="via points need planned: false")
        kin = robot.kinematics
        idx = robot.model.arms[arm]
        current = np.array(robot.model.joint_positions(idx.joints))
        waypoints = [current]
        seed = tuple(current)
        here = list(robot.model.grasp_pose(arm).position)
        here_yaw = hand_yaw(grasp, robot.model.grasp_pose(arm).orientation)
        for via in [] if planned else [*(params.get("via") or []), [*position, yaw]]:
            via_yaw = float(via[3]) if len(via) > 3 else yaw
            point = [float(v) for v in via[:3]]
            leg = kin.cartesian(arm, here, point, _turning(grasp, here_yaw, via_yaw), seed)
            if leg is None:
                raise GoalError("location_unreachable", reason="the straight path leaves the arm's reach",
                                point=point)
            waypoints += leg
            seed, here, here_yaw = tuple(leg[-1]), point, via_yaw
        if planned:
            q = kin.solve(arm, position, grasp_orientation(grasp, yaw))
            if q is None:
                raise GoalError("location_unreachable", reason="no collision-free IK solution", position=position,
                                grasp=grasp)
            path = kin.plan(arm, q)
            if path is None:
                raise GoalError("location_unreachable", reason="no collision-free arm path", position=position)
            waypoints = path
        return cls(robot, arm, waypoints, float(params.get("max_vel", 1.0)), planned)

    def tick(self, dt: float) -> bool:
        robot = self.robot
        target, last = self.motion.target(dt)
        drive_arm(robot.model, self.arm, target)
        actual = np.array(robot.model.joint_positions(robot.model.arms[self.arm].joints))
        error = float(np.max(np.abs(actual - target)))
        self.motion.lag = self.motion.lag + dt if error > self.lag_tolerance else 0.0
        if self.motion.lag > STUCK_S:
            grasp = robot.hands.grasps.get(self.arm)
            if grasp is not None and grasp.articulated:
                raise GoalError("container_stuck", reason="the door or drawer does not follow the hand",
                                part=robot.body_name(grasp.body))
            raise GoalError("location_unreachable", reason="the arm is blocked", lag=error,
                            by=arm_blockers(robot, self.arm))
        if last:
            self.motion.settle += dt
            if error < self.settle_tolerance:
                return True
            if self.motion.settle > 1.5:
                raise GoalError("location_unreachable", reason="the arm does not settle at the target", error=error)
        return False

    def result(self) -> dict[str, Any]:
        return {"angle": self.moved, "planned": self.planned,
                "joints": list(self.robot.model.joint_positions(self.robot.model.arms[self.arm].joints))}


def _synchronise(a: ArmMotion, b: ArmMotion) -> None:
    """Time two arms' trajectories alike, so that hands holding one object keep their distance:
    segment by segment when both have as many segments, else stretched to the same total."""
    if len(a.durations) == len(b.durations):
        a.durations = b.durations = [max(x, y) for x, y in zip(a.durations, b.durations)]
        return
    total = max(sum(a.durations), sum(b.durations))
    for motion in (a, b):
        scale = total / max(sum(motion.durations), 1e-9)
        motion.durations = [d * scale for d in motion.durations]


class ArmsGoal:
    """Both arms together: succeeds when both do, fails when either fails."""

    def __init__(self, robot: Manipulator, params: dict[str, Any],
                 make: Callable[[Manipulator, dict[str, Any]], ArmGoal] = ArmGoal.pose) -> None:
        self.goals = {}
        for arm in ("left", "right"):
            sub = dict(params[arm])
            sub["arm"] = arm
            self.goals[arm] = make(robot, sub)
        self.done = {arm: False for arm in self.goals}
        _synchronise(self.goals["left"].motion, self.goals["right"].motion)

    def tick(self, dt: float) -> bool:
        for arm, goal in self.goals.items():
            if not self.done[arm]:
                self.done[arm] = goal.tick(dt)
        return all(self.done.values())

    def result(self) -> dict[str, Any]:
        return {arm: goal.result() for arm, goal in self.goals.items()}


def held_pair(common: set[tuple[int, int]], furniture: set[int]) -> tuple[int, int]:
    """Of the (body, link) pairs both fingers touch, the one the hand holds: a loose thing
    rather than the furniture it lies in (a fork on a drawer's bottom, where the finger
    tips touch the bottom too), else the first."""
    loose = sorted(pair for pair in common if pair[0] not in furniture)
    return loose[0] if loose else sorted(common)[0]


class GripperGoal:
    """Move the fingers to an opening; end there or when they stall on contact."""

    def __init__(self, robot: Manipulator, params: dict[str, Any]) -> None:
        self.robot = robot
        self.hand = robot.arm_param(params, key="hand")
        self.target = float(params["position"])
        if not 0.0 <= self.target <= 0.12:
            raise GoalError("grip_failure", reason="finger opening outside 0..0.12 m", position=self.target)
        self.velocity = float(params.get("velocity", 0.05))
        self.end_velocity = float(params.get("end_velocity", self.velocity))
        start = robot.hands.opening(self.hand)
        self.closing = self.target < start - 1e-3
        self.elapsed = 0.0
        self.timeout = 2.0 + abs(self.target - start) / max(self.velocity, 1e-3)
        self.stalled = 0.0
        self.holding: str | None = None
        self.released = None if self.closing else robot.hands.release(self.hand, restore=False)

    def _restore(self) -> None:
        if self.released is not None:
            self.robot.hands.restore_collisions(self.hand, self.released)
            self.released = None

    def tick(self, dt: float) -> bool:
        try:
            done = self._tick(dt)
        except GoalError:
            self._restore()
            raise
        if done:
            self._restore()
        return done

    def _tick(self, dt: float) -> bool:
        hands = self.robot.hands
        self.elapsed += dt
        opening = hands.opening(self.hand)
        speed = self.end_velocity if abs(opening - self.target) < 0.01 else self.velocity
        hands.drive(self.hand, self.target, speed)
        if abs(opening - self.target) < 0.002:
            if self.closing and self.target < 0.005 and not any(hands.touch(self.hand)):
                raise GoalError("grip_failure", reason="the fingers closed on nothing", touch=[False, False])
            return True
        if self.closing:
            touched = hands.touched(self.hand)
            if touched[0] and touched[1]:
                self.stalled += dt
                if self.stalled > 0.15:
                    common = touched[0] & touched[1]
                    if not common:
                        raise GoalError("grip_failure", reason="the fingers touch different things")
                    return self._hold(common)
            else:
                self.stalled = 0.0
        if self.elapsed > self.timeout:
            if self.closing:
                # fingers that push a light thing along before both bear on it may never
                # stall together; closed on the same thing when time is up, they hold it
                touched = hands.touched(self.hand)
                common = touched[0] & touched[1]
                if common:
                    return self._hold(common)
            touch = hands.touch(self.hand)
            by = sorted(self.robot.body_name(b) for b in hands.touching_bodies(self.hand))
            raise GoalError("grip_failure", reason="the fingers are blocked", touch=list(touch), by=by)
        return False

    def _hold(self, common: set[tuple[int, int]]) -> bool:
        """Hold what both fingers are closed on; the goal is done."""
        body, link = held_pair(common, self.robot.static_bodies)
        self.holding = self.robot.grasp(self.hand, body, link)
        return True

    def result(self) -> dict[str, Any]:
        hands = self.robot.hands
        return {"touch": list(hands.touch(self.hand)), "opening": hands.opening(self.hand),
                "holding": self.holding is not None}


class CameraGoal:
    """Pan, tilt and zoom the camera."""

    def __init__(self, robot: Manipulator, params: dict[str, Any]) -> None:
        self.robot = robot
        state = robot.camera_state()
        self.pan = float(params.get("pan", state.pan))
        self.tilt = float(params.get("tilt", state.tilt))
        self.zoom = float(params.get("zoom", state.zoom))
        limits = robot.camera_limits()
        for name, value in (("pan", self.pan), ("tilt", self.tilt), ("zoom", self.zoom)):
            lo, hi = limits[name]
            if not lo <= value <= hi:
                raise GoalError("location_unreachable", reason=f"camera {name} outside {lo}..{hi}", value=value)

    def tick(self, dt: float) -> bool:
        robot = self.robot
        robot.drive_camera(self.pan, self.tilt)
        robot.zoom = robot.zoom + max(-dt, min(dt, self.zoom - robot.zoom))
        state = robot.camera_state()
        return abs(state.pan - self.pan) < 0.01 and abs(state.tilt - self.tilt) < 0.01 and abs(robot.zoom - self.zoom) < 1e-3

    def result(self) -> dict[str, Any]:
        state = self.robot.camera_state()
        return {"pan": state.pan, "tilt": state.tilt, "zoom": state.zoom}


class DryGoal:
    """Dry a hand's gripper (wipe it on the robot's towel): takes dry_s seconds."""

    def __init__(self, robot: Manipulator, params: dict[str, Any]) -> None:
        self.robot = robot
        self.hand = robot.arm_param(params, key="hand")
        if self.hand in robot.hands.grasps:
            raise GoalError("hand_unavailable", reason="the hand holds something", hand=self.hand)
        self.remaining = robot.hands.dry_seconds

    def tick(self, dt: float) -> bool:
        self.remaining -= dt
        if self.remaining <= 0:
            self.robot.hands.wet[self.hand] = False
            return True
        return False

    def result(self) -> dict[str, Any]:
        return {"hand": self.hand, "wet": self.robot.hands.wet[self.hand]}


def arm_blockers(robot: Manipulator, arm: str) -> list[str]:
    """The names of what the links and fingers of one arm touch now (the robot itself
    where one arm runs into the other or into the body)."""
    model = robot.model
    links = {*model.arms[arm].joints, *model.arms[arm].fingers}
    held = robot.hands.held_body(arm)
    return sorted({robot.body_name(c.body_b) for c in contact_points(model.client, model.body)
                   if c.link_a in links and c.body_b != held})
