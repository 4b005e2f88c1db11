"""Parallel grippers: finger control, touch sensing, and holding what both fingers touch.

Touch is a contact test on each finger link. A grasp holds only when both fingers really
touch the same body after the fingers stalled on it; then a constraint fixes the body to
the wrist so that carrying is stable (friction alone makes PyBullet grasps creep), and the
hand no longer collides with it (finger contacts against the constraint made the object
creep along the closing axis while the base drove); a holding hand reports both touches. A door
or drawer handle is held by a point constraint, so the door turns about its own hinge as
the hand pulls. Opening the fingers removes the constraint and the body falls under
physics. A wet gripper holds nothing (the grasp slips) until it is dried.

The hands publish `grasp_hooks`, called with every new grasp: the fault injector's slip
schedule attaches there.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import pybullet as p

from .contacts import contact_points
from .robot_model import ARMS, GRASP_OFFSET, RobotModel

FINGER_FORCE = 25.0
DRY_SECONDS = 3.0


@dataclass
class Grasp:
    """What a hand holds: the body, the link (-1 for objects), the constraint."""

    body: int
    link: int
    constraint: int
    relative: tuple[tuple[float, ...], tuple[float, ...]]
    articulated: bool
    started: float
    slip_at: float | None = None


@dataclass
class Hands:
    """Grasp state of both hands; whether each is wet, and how long drying one takes."""

    robot: RobotModel
    grasps: dict[str, Grasp] = field(default_factory=dict)
    wet: dict[str, bool] = field(default_factory=lambda: {arm: False for arm in ARMS})
    dry_seconds: float = DRY_SECONDS
    grasp_hooks: list[Callable[[str, Grasp], None]] = field(default_factory=list)

    @property
    def client(self) -> int:
        return self.robot.client

    def opening(self, hand: str) -> float:
        """Distance between the finger pads in metres."""
        return sum(self.robot.joint_positions(self.robot.arms[hand].fingers))

    def touch(self, hand: str) -> tuple[bool, bool]:
        """Whether each finger (left, right) touches something other than the robot."""
        if hand in self.grasps:
            return (True, True)
        out = []
        for finger in self.robot.arms[hand].fingers:
            contacts = contact_points(self.client, self.robot.body, link_a=finger)
            out.append(any(c.body_b != self.robot.body for c in contacts))
        return (out[0], out[1])

    def touched(self, hand: str) -> list[set[tuple[int, int]]]:
        """The (body, link) pairs each finger touches."""
        out = []
        for finger in self.robot.arms[hand].fingers:
            contacts = contact_points(self.client, self.robot.body, link_a=finger)
            out.append({(c.body_b, c.link_b) for c in contacts if c.body_b != self.robot.body})
        return out

    def touching_bodies(self, hand: str) -> set[int]:
        """Bodies either finger touches now (ignored by the arm's collision check)."""
        return {b for pairs in self.touched(hand) for b, _ in pairs}

    def held_body(self, hand: str) -> int | None:
        """The body a hand holds (objects only; a held handle is not carried)."""
        grasp = self.grasps.get(hand)
        return grasp.body if grasp is not None and not grasp.articulated else None

    def hold(self, hand: str, body: int, link: int, articulated: bool, time: float) -> Grasp:
        """Fix what both fingers touch to the wrist; then tell the grasp hooks."""
        robot = self.robot
        wrist = robot.link_pose(robot.arms[hand].wrist)
        inv_pos, inv_orn = p.invertTransform(wrist.position, wrist.orientation, physicsClientId=self.client)
        if articulated:
            point, _ = p.multiplyTransforms(wrist.position, wrist.orientation, GRASP_OFFSET, (0, 0, 0, 1),
                                            physicsClientId=self.client)
            state = p.getLinkState(body, link, computeForwardKinematics=True, physicsClientId=self.client)
            l_inv_pos, l_inv_orn = p.invertTransform(state[4], state[5], physicsClientId=self.client)
            child, _ = p.multiplyTransforms(l_inv_pos, l_inv_orn, point, (0, 0, 0, 1), physicsClientId=self.client)
            cid = p.createConstraint(robot.body, robot.arms[hand].wrist, body, link, p.JOINT_POINT2POINT, [0, 0, 0],
                                     GRASP_OFFSET, child, physicsClientId=self.client)
            p.changeConstraint(cid, maxForce=400.0, physicsClientId=self.client)
            for finger in robot.arms[hand].fingers:
                p.setCollisionFilterPair(robot.body, body, finger, link, 0, physicsClientId=self.client)
            relative: tuple[tuple[float, ...], tuple[float, ...]] = (tuple(child), (0.0, 0.0, 0.0, 1.0))
        else:
            p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=self.client)
            self.drive(hand, self.opening(hand), 0.01)
            for link_a in (*robot.arms[hand].fingers, robot.arms[hand].wrist):
                p.setCollisionFilterPair(robot.body, body, link_a, -1, 0, physicsClientId=self.client)
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
            rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, pos, orn, physicsClientId=self.client)
            cid = p.createConstraint(robot.body, robot.arms[hand].wrist, body, -1, p.JOINT_FIXED, [0, 0, 0],
                                     rel_pos, [0, 0, 0], rel_orn, [0, 0, 0, 1], physicsClientId=self.client)
            p.changeConstraint(cid, maxForce=200.0, physicsClientId=self.client)
            relative = (tuple(rel_pos), tuple(rel_orn))
        grasp = Grasp(body, link, cid, relative, articulated, time)
        self.grasps[hand] = grasp
        for hook in self.grasp_hooks:
            hook(hand, grasp)
        return grasp

    def release(self, hand: str, restore: bool = True) -> Grasp | None:
        """Remove a hand's grasp constraint (the body falls or the door stays where it is).

        With `restore=False` the fingers stay free of the released body until
        `restore_collisions` is called: opening fingers that drifted into a held body
        while it did not collide with them must first get out of it."""
        grasp = self.grasps.pop(hand, None)
        if grasp is None:
            return None
        p.removeConstraint(grasp.constraint, physicsClientId=self.client)
        if restore:
            self.restore_collisions(hand, grasp)
        return grasp

    def restore_collisions(self, hand: str, grasp: Grasp) -> None:
        """Let the fingers (and the wrist) collide with a released body again."""
        if grasp.articulated:
            for finger in self.robot.arms[hand].fingers:
                p.setCollisionFilterPair(self.robot.body, grasp.body, finger, grasp.link, 1, physicsClientId=self.client)
        else:
            for link_a in (*self.robot.arms[hand].fingers, self.robot.arms[hand].wrist):
                p.setCollisionFilterPair(self.robot.body, grasp.body, link_a, -1, 1, physicsClientId=self.client)
            p.changeDynamics(grasp.body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=self.client)
            p.changeDynamics(grasp.body, -1, activationState=p.ACTIVATION_STATE_WAKE_UP, physicsClientId=self.client)
        return grasp

    def place_held(self, hand: str) -> tuple[int, tuple, tuple] | None:
        """Teleport a held body to where the (teleported) wrist carries it; returns the old pose."""
        grasp = self.grasps.get(hand)
        if grasp is None or grasp.articulated:
            return None
        old = p.getBasePositionAndOrientation(grasp.body, physicsClientId=self.client)
        wrist = self.robot.link_pose(self.robot.arms[hand].wrist)
        pos, orn = p.multiplyTransforms(wrist.position, wrist.orientation, *grasp.relative, physicsClientId=self.client)
        p.resetBasePositionAndOrientation(grasp.body, pos, orn, physicsClientId=self.client)
        return grasp.body, old[0], old[1]

    def restore_held(self, hand: str, moved: tuple[int, tuple, tuple]) -> None:
        """Put a body moved by place_held back."""
        body, pos, orn = moved
        p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.client)

    def drive(self, hand: str, opening: float, velocity: float) -> None:
        """Finger motor targets for an opening (each finger half of it)."""
        fingers = self.robot.arms[hand].fingers
        for finger in fingers:
            p.setJointMotorControl2(self.robot.body, finger, p.POSITION_CONTROL, targetPosition=opening / 2,
                                    force=FINGER_FORCE, maxVelocity=max(velocity / 2, 1e-3),
                                    physicsClientId=self.client)
