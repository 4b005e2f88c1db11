"""Perception from the mast camera: what is in view, not occluded, with seeded noise.

An object is seen when one of its sample points (its middle and near its top) lies in the
view frustum and a ray from the camera reaches it first (rayTestBatch). A closed door or
the worktop over a closed drawer stops the rays, so what is inside stays hidden. Percepts
carry no identity for objects (the knowledge base associates them); furniture parts and
devices of the semantic map come with their name and state.

The camera looks from the robot's mast (`Mast`) into the scene and asks the processes
(`DeviceStates`) what it cannot see in the geometry: whether a device is on, whether a pot
boils. The fault injector acts through what the camera publishes: `pose_noise`, and
`misdetection_hooks` that may drop a visible thing.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np
import pybullet as p

from .objects import SimObject
from .scene import Scene
from .values import LinkPose, Percept, Pose, PoseNoise

FOV_DEG = 60.0
LONG_THING = 4.0   # a box this many times longer than it is high is also seen by its ends
ASPECT = 4.0 / 3.0
NEAR, FAR = 0.1, 6.0


class Mast(Protocol):
    """What the camera needs of the robot that carries it: where it looks from, and its zoom."""

    zoom: float

    def camera_pose(self) -> LinkPose: ...


class DeviceStates(Protocol):
    """What the camera needs of the processes: the states it reports but cannot see."""

    def is_on(self, device: str) -> bool: ...

    def boiling(self, obj: SimObject) -> bool: ...


class Camera:
    """The simulated camera: frustum, occlusion rays, noise, percept building."""

    def __init__(self, scene: Scene, mast: Mast, devices: DeviceStates) -> None:
        self.scene = scene
        self.mast = mast
        self.devices = devices
        self.client = scene.client
        self.pose_noise = PoseNoise(0.0, 0.0)
        # Each asked, in order, of every visible thing by name; True drops it from the percepts.
        self.misdetection_hooks: list[Callable[[str], bool]] = []

    def _frame(self) -> tuple[np.ndarray, np.ndarray]:
        pose = self.mast.camera_pose()
        rot = np.array(p.getMatrixFromQuaternion(pose.orientation, physicsClientId=self.client)).reshape(3, 3)
        return np.array(pose.position), rot

    def in_frustum(self, point: np.ndarray, origin: np.ndarray, rot: np.ndarray) -> bool:
        """True if a world point lies in the view frustum at the current zoom."""
        local = rot.T @ (point - origin)
        depth = local[0]
        if not NEAR <= depth <= FAR:
            return False
        half_v = math.radians(FOV_DEG / self.mast.zoom) / 2
        half_h = math.atan(math.tan(half_v) * ASPECT)
        return abs(local[1]) <= depth * math.tan(half_h) and abs(local[2]) <= depth * math.tan(half_v)

    def visible_points(self, targets: list[tuple[np.ndarray, int, int | None]]) -> list[bool]:
        """For (point, body, link) targets: in view and the ray hits that body first."""
        origin, rot = self._frame()
        start = origin + rot[:, 0] * 0.03
        results = [False] * len(targets)
        todo = [k for k, (pt, _, _) in enumerate(targets) if self.in_frustum(pt, origin, rot)]
        if not todo:
            return results
        hits = p.rayTestBatch([start.tolist()] * len(todo), [targets[k][0].tolist() for k in todo],
                              physicsClientId=self.client)
        for k, hit in zip(todo, hits):
            _, body, link = targets[k]
            hit_body, hit_link, fraction = hit[0], hit[1], hit[2]
            if hit_body == -1 or fraction > 0.995:
                results[k] = True
            elif hit_body == body and (link is None or hit_link == link):
                results[k] = True
        return results

    def visible_point(self, point: tuple[float, float, float]) -> bool:
        """In view and nothing in the way up to 2 cm before the point."""
        origin, rot = self._frame()
        target = np.array(point, float)
        if not self.in_frustum(target, origin, rot):
            return False
        start = origin + rot[:, 0] * 0.03
        direction = target - start
        end = start + direction * max(0.0, 1.0 - 0.02 / max(float(np.linalg.norm(direction)), 1e-6))
        hit = p.rayTest(start.tolist(), end.tolist(), physicsClientId=self.client)[0]
        return hit[0] == -1

    def views_clear(self, points: list[tuple[float, float, float]]) -> list[bool]:
        """For each point: in view, and nothing in the way up to 2 cm before it, as a
        depth image would show (``visible_point`` for many points, one ray batch)."""
        origin, rot = self._frame()
        start = origin + rot[:, 0] * 0.03
        results = [False] * len(points)
        ends, todo = [], []
        for k, point in enumerate(points):
            target = np.array(point, float)
            if not self.in_frustum(target, origin, rot):
                continue
            direction = target - start
            ends.append((start + direction * max(0.0, 1.0 - 0.02 / max(float(np.linalg.norm(direction)), 1e-6))).tolist())
            todo.append(k)
        if todo:
            hits = p.rayTestBatch([start.tolist()] * len(todo), ends, physicsClientId=self.client)
            for k, hit in zip(todo, hits):
                results[k] = hit[0] == -1
        return results

    def _object_targets(self, obj: SimObject) -> list[tuple[np.ndarray, int, int | None]]:
        """Points of the object the camera may see it by: along its height, and for a long
        flat thing (a fork, a knife) near both ends of its length too, as a depth camera
        sees a fork standing up behind a drawer's front by its handle."""
        pos, orn = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(orn, physicsClientId=self.client)).reshape(3, 3)
        h = obj.type.height
        local = [(0.0, 0.0, h * f) for f in (0.1, 0.5, 0.92)]
        if obj.type.shape == "box" and obj.type.size[0] > LONG_THING * h:
            local += [(u * obj.type.size[0], 0.0, h / 2) for u in (-0.4, 0.4)]
        return [(np.array(pos) + rot @ np.array(point), obj.body, None) for point in local]

    def perceive(self) -> list[Percept]:
        """Percepts of the visible objects and named parts, in a stable order."""
        scene = self.scene
        targets: list[tuple[np.ndarray, int, int | None]] = []
        owners: list[tuple[str, str]] = []
        for name in sorted(scene.objects):
            for target in self._object_targets(scene.objects[name]):
                targets.append(target)
                owners.append(("object", name))
        for name in sorted(scene.kitchen.parts):
            part = scene.kitchen.parts[name]
            targets.append((np.array(scene.handle_position(name)), part.body, part.joint))
            owners.append(("part", name))
        for name in sorted(scene.kitchen.devices):
            device = scene.kitchen.devices[name]
            pos, _ = p.getBasePositionAndOrientation(device.switch, physicsClientId=self.client)
            targets.append((np.array(pos) + np.array([0.0, 0.0, 0.025]), device.switch, None))
            owners.append(("device", name))
        seen: dict[tuple[str, str], bool] = {}
        for owner, ok in zip(owners, self.visible_points(targets)):
            seen[owner] = seen.get(owner, False) or ok
        noise = self.pose_noise
        percepts = []
        for (kind, name), ok in seen.items():
            if not ok or any(dropped(name) for dropped in self.misdetection_hooks):
                continue
            percepts.append(self._percept(kind, name, noise.position_m, noise.yaw_rad))
        return percepts

    def _noisy(self, pos: Any, yaw: float, sigma: float, sigma_yaw: float) -> Pose:
        rng = self.scene.rng
        dx, dy, dz = rng.normal(0.0, sigma, 3) if sigma > 0 else (0.0, 0.0, 0.0)
        dyaw = float(rng.normal(0.0, sigma_yaw)) if sigma_yaw > 0 else 0.0
        yaw = math.atan2(math.sin(yaw + dyaw), math.cos(yaw + dyaw))
        return Pose(float(pos[0] + dx), float(pos[1] + dy), float(pos[2] + dz), yaw)

    def _percept(self, kind: str, name: str, sigma: float, sigma_yaw: float) -> Percept:
        scene = self.scene
        if kind == "object":
            obj = scene.objects[name]
            pos, orn = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
            yaw = p.getEulerFromQuaternion(orn, physicsClientId=self.client)[2]
            props: dict[str, Any] = {"status": obj.status}
            if obj.colour is not None:
                props["colour"] = obj.colour
            if obj.type.is_container:
                props["content"] = sorted(k for k, v in obj.content.items() if v > 1e-4)
                props["fill_level"] = round(obj.fill_level, 3)
                props["boiling"] = self.devices.boiling(obj)
            # A percept locates the middle of what is seen, not the body frame at its bottom.
            centre = (pos[0], pos[1], pos[2] + obj.type.height / 2)
            return Percept(obj.type.name, self._noisy(centre, yaw, sigma, sigma_yaw), props)
        if kind == "part":
            part = scene.kitchen.parts[name]
            value = scene.part_position(name)
            props = {"opening": value} if part.kind == "prismatic" else {"angle": value}
            kind_name = "drawer" if part.kind == "prismatic" else "door"
            x, y, z = scene.handle_position(name)
            return Percept(kind_name, self._noisy((x, y, z), 0.0, sigma, 0.0), props, name=name)
        device = scene.kitchen.devices[name]
        x, y, z = device.position
        return Percept(device.kind, self._noisy((x, y, z), 0.0, sigma, 0.0), {"on": self.devices.is_on(name)},
                       name=name)

    def render(self, width: int, height: int) -> np.ndarray:
        """An RGB image from the camera (TinyRenderer)."""
        origin, rot = self._frame()
        target = origin + rot[:, 0]
        view = p.computeViewMatrix(origin.tolist(), target.tolist(), rot[:, 2].tolist(), physicsClientId=self.client)
        proj = p.computeProjectionMatrixFOV(FOV_DEG / self.mast.zoom, width / height, NEAR, FAR,
                                            physicsClientId=self.client)
        image = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=self.client)
        rgba = np.reshape(np.asarray(image[2], dtype=np.uint8), (height, width, 4))
        return rgba[:, :, :3].copy()
