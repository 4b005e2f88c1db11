"""The robot interface: basic goals by name, their controllers, and the robot's state.

Goals run on channels (base, each arm, each hand, camera); `Robot.GOALS` names each
goal's controller, the parameters it reads and its channel, the one place the simulator
says so (the executive checks it against the knowledge base's table of basic goals). A new base or camera goal
preempts the running one; an arm or hand that is busy refuses a new goal with
hand_unavailable. A hand that loses what it held (a slip) fails the goals that were moving
it with entity_lost.

The robot stands in the scene (scene.py: the client, the bodies and their names, the
clock, the generator) and knows nothing above it. Its controllers reach it through the
interfaces they declare (`base.Chassis`, `controllers.Manipulator`); the camera
(`perception.Mast`), the fault injector (`faults.Holding`) and the geometry oracle
(`geometry.Reacher`) likewise.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
import pybullet as p

from . import b21_model as model
from .arm import ArmKinematics, drive_arm
from .base import BaseNavigate, BaseTurn
from .controllers import ArmGoal, ArmsGoal, CameraGoal, DryGoal, GripperGoal
from .goals import Failure, GoalError, GoalHandle, GoalKind
from .gripper import Hands
from .navigation import FOOTPRINT, FloorGrid, FloorRectangles, Reach
from .robot_model import ARMS, RobotModel
from .scene import Scene
from .values import CameraState, LinkPose, Pose2D, RobotState

IDLE_TOLERANCE = 0.05  # rad: an arm this close to its idle pose counts as idle
ZOOM_LIMITS = (1.0, 4.0)
HANDLE_REACH = 0.1     # m from the middle of a handle bar within which a grip holds it


class Robot:
    """The B21 in the simulator: start goals, read state."""

    GOALS: dict[str, GoalKind] = {
        "base_turn": GoalKind(BaseTurn, ("angle", "max_vel"), "base"),
        "base_navigate": GoalKind(BaseNavigate, ("x", "y", "yaw", "waypoints", "max_vel", "end_vel", "avoid"),
                                  "base"),
        "arm_joints": GoalKind(ArmGoal.joints, ("arm", "angles", "max_vel", "planned"), "arm"),
        "arm_pose": GoalKind(ArmGoal.pose, ("arm", "position", "grasp", "yaw", "via", "planned", "max_vel"), "arm"),
        "arms_pose": GoalKind(ArmsGoal, ("left", "right"), "both_arms"),
        "wrist_turn": GoalKind(ArmGoal.wrists, ("arm", "angle", "by", "joint", "max_vel"), "arm"),
        "gripper": GoalKind(GripperGoal, ("hand", "position", "velocity", "end_velocity"), "hand"),
        "camera": GoalKind(CameraGoal, ("pan", "tilt", "zoom"), "camera"),
        "gripper_dry": GoalKind(DryGoal, ("hand",), "hand")}

    def __init__(self, scene: Scene, start: tuple[float, float, float]) -> None:
        self.scene = scene
        self.client = scene.client
        self.model = RobotModel(scene.client, str(scene.world.robot_model), start)
        self.hands = Hands(self.model)
        self.kinematics = ArmKinematics(self.model, lambda: set(self.static_bodies), self.hands, scene.rng)
        self.floor = scene.floor
        self.static_bodies = set(scene.kitchen.static_bodies())
        self.obstacles = scene.obstacles
        self.zoom = 1.0
        self._base = Pose2D(*start)
        self._base_velocity = (0.0, 0.0, 0.0)
        self.running: dict[str, tuple[GoalHandle, Any]] = {}
        self._floor_grids: dict[float, tuple[tuple, FloorGrid]] = {}   # by the lowest top
        self._rectangles = FloorRectangles(self.client)
        self.tails: dict[str, Any] = {}
        for arm in ARMS:
            self.model.set_arm(arm, model.IDLE)
            drive_arm(self.model, arm, np.array(model.IDLE))
            self.hands.drive(arm, 0.08, 0.1)
            for finger in self.model.arms[arm].fingers:
                p.resetJointState(self.model.body, finger, 0.04, physicsClientId=self.client)
        for joint in (self.model.pan, self.model.tilt):
            p.setJointMotorControl2(self.model.body, joint, p.POSITION_CONTROL, targetPosition=0.0, force=20.0,
                                    maxVelocity=1.5, physicsClientId=self.client)

    # --- goals -----------------------------------------------------------------------
    def start(self, goal: str, params: dict[str, Any] | None = None) -> GoalHandle:
        """Start a basic goal; it runs while the simulator steps. Unknown names raise ValueError."""
        params = dict(params or {})
        if goal not in self.GOALS:
            raise ValueError(f"unknown basic goal {goal!r} (one of {', '.join(self.GOALS)})")
        handle = GoalHandle(goal, params, self.scene.time)
        channels = self.GOALS[goal].channels(params)
        for channel in channels:
            # A goal cancelled earlier in this control tick ends now, not at the next step:
            # its channel is free for the goal that follows it.
            if channel in self.running and self.running[channel][0].cancelled:
                cancelled = self.running[channel][0]
                self._end(cancelled)
                cancelled.succeed(self.scene.time, cancelled=True)
        busy = [c for c in channels if c in self.running and c.startswith(("arm", "hand"))]
        if busy:
            handle.fail(self.scene.time, Failure("hand_unavailable", {"reason": "busy", "channel": busy[0]}))
            return handle
        try:
            controller = self.GOALS[goal].controller(self, params)
        except GoalError as error:
            handle.fail(self.scene.time, error.failure)
            return handle
        except (KeyError, TypeError, ValueError) as error:
            raise ValueError(f"bad parameters for {goal}: {error}") from error
        for channel in channels:
            if channel in self.running:
                self.running.pop(channel)[0].cancel()
            self.tails.pop(channel, None)
            self.running[channel] = (handle, controller)
        return handle

    def tick(self, dt: float) -> None:
        """Run every controller for one step; end goals that finished or failed."""
        for channel, tail in list(self.tails.items()):
            if tail.tick(dt):
                del self.tails[channel]
        seen: set[int] = set()
        for channel, (handle, controller) in list(self.running.items()):
            if id(handle) in seen or handle.done:
                continue
            seen.add(id(handle))
            if handle.cancelled:
                self._end(handle)
                handle.succeed(self.scene.time, cancelled=True)
                continue
            try:
                finished = controller.tick(dt)
            except GoalError as error:
                self._end(handle)
                self._stop(channel)
                handle.fail(self.scene.time, error.failure)
                continue
            if finished:
                self._end(handle)
                handle.succeed(self.scene.time, **controller.result())
            elif getattr(controller, "finished", False):
                self._end(handle)
                self.tails[channel] = controller
                handle.succeed(self.scene.time, **controller.result())

    def _end(self, handle: GoalHandle) -> None:
        for channel in [c for c, (h, _) in self.running.items() if h is handle]:
            del self.running[channel]

    def _stop(self, channel: str) -> None:
        """Hold an arm where it is after a failure (no drifting towards a stale target)."""
        if channel.startswith("arm:"):
            arm = channel[4:]
            drive_arm(self.model, arm, np.array(self.model.joint_positions(self.model.arms[arm].joints)))
        if channel == "base":
            self._base_velocity = (0.0, 0.0, 0.0)

    def lose(self, hand: str, reason: str) -> None:
        """A held object slipped: release it and fail the goals that move it."""
        grasp = self.hands.release(hand)
        if grasp is None:
            return
        for channel in (f"arm:{hand}", "base"):
            if channel in self.running:
                handle, _ = self.running[channel]
                self._end(handle)
                self._stop(channel)
                handle.fail(self.scene.time, Failure("entity_lost", {"reason": reason, "hand": hand}))

    # --- helpers the controllers use ---------------------------------------------------
    def arm_param(self, params: dict[str, Any], key: str = "arm") -> str:
        """The arm or hand named in params (ValueError if it is not left or right)."""
        value = params.get(key)
        if value not in ARMS:
            raise ValueError(f"'{key}' must be left or right, got {value!r}")
        return str(value)

    def base_pose(self) -> Pose2D:
        return self._base

    def set_base(self, x: float, y: float, yaw: float, velocity: tuple[float, float, float]) -> None:
        """Move the kinematic base."""
        yaw = math.atan2(math.sin(yaw), math.cos(yaw))
        self._base = Pose2D(float(x), float(y), float(yaw))
        self._base_velocity = velocity
        p.resetBasePositionAndOrientation(self.model.body, [x, y, 0.0], p.getQuaternionFromEuler([0, 0, yaw]),
                                          physicsClientId=self.client)

    def shoulder_position(self, arm: str) -> tuple[float, float, float]:
        x, y, yaw = self._base
        sx, sy, sz = model.SHOULDER
        sy = sy if arm == "left" else -sy
        return (x + math.cos(yaw) * sx - math.sin(yaw) * sy, y + math.sin(yaw) * sx + math.cos(yaw) * sy, sz)

    def floor_grid(self, extra: set[int] = frozenset(),  # type: ignore[assignment]
                   avoid: tuple[tuple[float, float, float, float], ...] = (), min_top: float = 0.02) -> FloorGrid:
        """The floor plan now: furniture at its current articulation, obstacles, extra bodies,
        and the rectangles [x, y, half_x, half_y] a goal asks to avoid; of the boxes those
        whose top is above `min_top` (m: the floor's plan, or that of the furniture an arm
        held out at that height meets)."""
        boxes = [b for b in self.scene.builder.boxes if b.body in self.static_bodies or b.body in self.obstacles]
        doors = frozenset((part.body, part.joint) for part in self.scene.kitchen.parts.values()
                          if part.kind == "revolute")
        rects = self._rectangles(boxes, swinging=doors, min_top=min_top)
        for body in extra:
            if body not in self.static_bodies and body not in self.obstacles:
                lo, hi = p.getAABB(body, physicsClientId=self.client)
                centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2])
                rects.append((centre, np.diag([(hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2])))
        for x, y, hx, hy in avoid:
            rects.append((np.array([x, y]), np.diag([hx, hy])))
        key = tuple(round(float(v), 4) for centre, axes in rects for v in (*centre, *axes.ravel()))
        last = self._floor_grids.get(min_top)
        if last is None or last[0] != key:
            # The clearance grid costs a pass over the floor a box; the floor plan changes
            # only when a door, a drawer or an obstacle moves.
            if len(self._floor_grids) > 4:
                self._floor_grids.clear()
            last = self._floor_grids[min_top] = (key, FloorGrid(self.scene.world.room_size, rects))
        return last[1]

    def reach(self) -> Reach:
        """How far out from the base's centre the arms' links and what the hands carry
        reach now, the height of the lowest of them beyond the base's footprint (from
        their bounding boxes), where the hands and what they carry are, and whether a
        hand holds a door or drawer."""
        x, y, _ = self._base
        parts = [(self.model.body, link) for arm in ARMS for link in self.model.arms[arm].links]
        # a door or drawer held by its handle is not carried: the base drives with it
        parts += [(g.body, -1) for g in self.hands.grasps.values() if not g.articulated]
        radius, low = 0.0, math.inf
        for body, link in parts:
            lo, hi = p.getAABB(body, link, physicsClientId=self.client)
            out = max(math.hypot(cx - x, cy - y) for cx in (lo[0], hi[0]) for cy in (lo[1], hi[1]))
            radius = max(radius, out)
            if out > FOOTPRINT:
                low = min(low, lo[2])
        hands = [self.model.grasp_pose(arm).position[:2] for arm in ARMS]
        hands += [p.getBasePositionAndOrientation(body, physicsClientId=self.client)[0][:2]
                  for body, link in parts if link == -1]
        return Reach(radius, low if low < math.inf else 0.0, tuple((float(hx), float(hy)) for hx, hy in hands),
                     any(g.articulated for g in self.hands.grasps.values()))

    def hands_held(self) -> set[int]:
        return {g.body for g in self.hands.grasps.values()}

    def body_name(self, body: int) -> str:
        return self.scene.body_name(body)

    def grasp(self, hand: str, body: int, link: int) -> str:
        """Both fingers stalled on (body, link): hold it unless the gripper is wet."""
        name = self.scene.body_name(body)
        if self.hands.wet[hand]:
            raise GoalError("grip_failure", reason="the object slips out of the wet gripper", hand=hand, wet=True)
        part = next((part for part in self.scene.kitchen.parts.values() if part.body == body), None)
        articulated = part is not None
        if body in self.static_bodies and not articulated:
            raise GoalError("grip_failure", reason="cannot hold fixed furniture", body=name)
        if part is not None:
            # a door or drawer is held by its handle bar; fingers closed on its shelf or
            # bottom (reaching past a fork that was not there) hold nothing
            grip = self.model.grasp_pose(hand).position
            if math.dist(grip, self.scene.handle_position(part.name)) > HANDLE_REACH:
                raise GoalError("grip_failure", reason="the fingers closed on furniture, not on its handle",
                                hand=hand, body=name)
        self.hands.hold(hand, body, link, articulated, self.scene.time)
        return name

    def release(self, hand: str) -> None:
        self.hands.release(hand)

    def camera_limits(self) -> dict[str, tuple[float, float]]:
        return {"pan": (model.CAMERA_PAN[0], model.CAMERA_PAN[1]), "tilt": (model.CAMERA_TILT[0], model.CAMERA_TILT[1]),
                "zoom": ZOOM_LIMITS}

    def drive_camera(self, pan: float, tilt: float) -> None:
        p.setJointMotorControlArray(self.model.body, [self.model.pan, self.model.tilt], p.POSITION_CONTROL,
                                    targetPositions=[pan, tilt], forces=[20.0, 20.0], physicsClientId=self.client)

    def camera_pose(self) -> LinkPose:
        """World pose of the camera's optical frame (+x is the viewing direction)."""
        return self.model.camera_pose()

    def camera_state(self) -> CameraState:
        pan, tilt = self.model.joint_positions([self.model.pan, self.model.tilt])
        return CameraState(pan, tilt, self.zoom)

    # --- state ---------------------------------------------------------------------------
    def state(self) -> RobotState:
        """The robot's state now (a few PyBullet reads)."""
        joints, moving, fingers, touch, hands, idle = {}, {}, {}, {}, {}, {}
        for arm in ARMS:
            idx = self.model.arms[arm]
            states = p.getJointStates(self.model.body, idx.joints, physicsClientId=self.client)
            joints[arm] = tuple(s[0] for s in states)
            hands[arm] = self.model.grasp_pose(arm).position
            idle[arm] = all(abs(a - b) < IDLE_TOLERANCE for a, b in zip(joints[arm], model.IDLE))
            moving[arm] = f"arm:{arm}" in self.running or any(abs(s[1]) > 0.02 for s in states)
            fingers[arm] = self.hands.opening(arm)
            touch[arm] = self.hands.touch(arm)
        vx, vy, w = self._base_velocity
        base_moving = "base" in self.running or "base" in self.tails or math.hypot(vx, vy) > 1e-4 or abs(w) > 1e-4
        return RobotState(time=self.scene.time, base=self._base, base_velocity=self._base_velocity,
                          base_moving=base_moving, joints=joints, arm_moving=moving, fingers=fingers, touch=touch,
                          camera=self.camera_state(), hands=hands, idle=idle, wet=dict(self.hands.wet))
