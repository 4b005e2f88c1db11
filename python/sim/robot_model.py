"""The loaded robot: joint and link indices by name, limits, and cheap state reads.

The model has no fixed links (fewer links, faster steps), so the grasp frame and the
camera's optical frame are computed here as fixed offsets from the wrist and tilt links.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import pybullet as p

from . import b21_model as model
from .values import LinkPose

ARMS = ("left", "right")
GRASP_OFFSET = (model.PALM + model.GRASP_DEPTH, 0.0, 0.0)
CAMERA_OFFSET = (0.07, 0.0, 0.04)


@dataclass(frozen=True)
class ArmIndices:
    """The joint indices of one arm and its hand."""

    joints: tuple[int, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    wrist: int
    fingers: tuple[int, int]
    links: frozenset[int]


class RobotModel:
    """Index tables of the loaded B21 and small helpers over its links."""

    def __init__(self, client: int, path: str, start: tuple[float, float, float]) -> None:
        self.client = client
        x, y, yaw = start
        self.path = Path(path)
        self.body = p.loadURDF(path, [x, y, 0.0], p.getQuaternionFromEuler([0, 0, yaw]), useFixedBase=True,
                               physicsClientId=client)
        joints: dict[str, int] = {}
        links: dict[str, int] = {}
        limits: dict[int, tuple[float, float]] = {}
        for j in range(p.getNumJoints(self.body, physicsClientId=client)):
            info = p.getJointInfo(self.body, j, physicsClientId=client)
            joints[info[1].decode()] = j
            links[info[12].decode()] = j
            limits[j] = (info[8], info[9])
        self.joint_index = joints
        self.link_index = links
        self.movable = [j for j in range(p.getNumJoints(self.body, physicsClientId=client))
                        if p.getJointInfo(self.body, j, physicsClientId=client)[2] != p.JOINT_FIXED]
        self.lower = [limits[j][0] for j in self.movable]
        self.upper = [limits[j][1] for j in self.movable]
        self.arms: dict[str, ArmIndices] = {}
        for arm in ARMS:
            idx = tuple(joints[f"{arm}_{name}"] for name in model.ARM_JOINTS)
            fingers = (joints[f"{arm}_finger_l_joint"], joints[f"{arm}_finger_r_joint"])
            self.arms[arm] = ArmIndices(idx, tuple(limits[j][0] for j in idx), tuple(limits[j][1] for j in idx),
                                        idx[-1], fingers, frozenset((*idx, *fingers)))
        self.pan = joints["camera_pan"]
        self.tilt = joints["camera_tilt"]
        for j in self.movable:
            p.changeDynamics(self.body, j, jointDamping=0.1, physicsClientId=client)
        for arm in ARMS:
            for finger in self.arms[arm].fingers:
                p.changeDynamics(self.body, finger, lateralFriction=1.2, physicsClientId=client)

    def joint_positions(self, indices: tuple[int, ...] | list[int]) -> tuple[float, ...]:
        """Current positions of the given joints."""
        states = p.getJointStates(self.body, indices, physicsClientId=self.client)
        return tuple(s[0] for s in states)

    def joint_velocities(self, indices: tuple[int, ...] | list[int]) -> tuple[float, ...]:
        """Current velocities of the given joints."""
        states = p.getJointStates(self.body, indices, physicsClientId=self.client)
        return tuple(s[1] for s in states)

    def link_pose(self, link: int) -> LinkPose:
        """World pose of a link frame."""
        state = p.getLinkState(self.body, link, computeForwardKinematics=True, physicsClientId=self.client)
        return LinkPose(tuple(state[4]), tuple(state[5]))  # type: ignore[arg-type]

    def grasp_pose(self, arm: str) -> LinkPose:
        """World pose of the grasp frame (between the fingers) of an arm."""
        wrist = self.link_pose(self.arms[arm].wrist)
        position, orientation = p.multiplyTransforms(wrist.position, wrist.orientation, GRASP_OFFSET, (0, 0, 0, 1),
                                                     physicsClientId=self.client)
        return LinkPose(tuple(position), tuple(orientation))  # type: ignore[arg-type]

    def camera_pose(self) -> LinkPose:
        """World pose of the camera's optical frame (+x is the viewing direction)."""
        tilt = self.link_pose(self.tilt)
        position, orientation = p.multiplyTransforms(tilt.position, tilt.orientation, CAMERA_OFFSET, (0, 0, 0, 1),
                                                     physicsClientId=self.client)
        return LinkPose(tuple(position), tuple(orientation))  # type: ignore[arg-type]

    def set_arm(self, arm: str, angles: Sequence[float], velocities: Sequence[float] | None = None) -> None:
        """Teleport an arm's joints, at rest or at the given velocities (for IK and collision
        checks inside a saved state, and to put the arm back after them)."""
        joints = self.arms[arm].joints
        speeds = [0.0] * len(joints) if velocities is None else velocities
        p.resetJointStatesMultiDof(self.body, joints, targetValues=[[float(q)] for q in angles],
                                   targetVelocities=[[float(v)] for v in speeds], physicsClientId=self.client)
