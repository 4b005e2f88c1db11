"""Processes physics does not give: switches, water from the tap, heat, boiling, cooking, pouring.

Contents are bookkeeping on the containers (litres of water, kilograms of pasta), updated
at 30 Hz: a running tap fills the upright container under its spout; the hot plate heats
what stands on it (lumped heat capacity, linear losses); water boils at boil_c and then
evaporates with the surplus power; pasta in boiling water cooks after pasta_cook_s; a
container tipped past pour_tilt_rad pours from its lowest rim point into the container
underneath (a colander keeps the pasta and lets the water through), or spills.

The processes read the scene's objects and devices and the robot's fingertips and wrists
(what presses a switch); perception asks them `is_on` and `boiling`.
"""
from __future__ import annotations

import math

import numpy as np
import pybullet as p

from .contacts import contact_points
from .objects import SimObject
from .robot_model import RobotModel
from .scene import Scene

EVERY = 8
WATER_HEAT = 4186.0
POT_HEAT = 500.0
LOSS_W_PER_K = 3.0
LATENT = 2.26e6
POT_MAX_C = 250.0


class Processes:
    """Device switches and the content model of every container."""

    def __init__(self, scene: Scene, robot: RobotModel) -> None:
        self.scene = scene
        self.robot = robot
        self.client = scene.client
        self.config = scene.world.processes
        self.on: dict[str, bool] = {name: False for name in scene.kitchen.devices}
        self._pressed: dict[str, bool] = {name: False for name in scene.kitchen.devices}
        self._counter = 0
        self.spilled = 0.0

    def is_on(self, device: str) -> bool:
        """Whether a device (tap, hot plate) is switched on."""
        return self.on[device]

    def boiling(self, obj: SimObject) -> bool:
        """Water in the container at the boiling point."""
        return obj.content.get("water", 0.0) > 1e-4 and obj.temperature >= self.config["boil_c"] - 1e-6

    def tick(self, dt: float) -> None:
        self._counter += 1
        if self._counter % EVERY:
            return
        step = dt * EVERY
        self._switches()
        frames = {name: p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
                  for name, obj in self.scene.objects.items() if obj.type.is_container}
        for name, device in self.scene.kitchen.devices.items():
            if device.kind == "tap" and self.on[name]:
                self._tap(step, frames, name)
        heated = self._heated(frames)
        for name in frames:
            obj = self.scene.objects[name]
            self._thermal(obj, heated.get(name, 0.0), step)
            self._pour(obj, frames, step)

    def _switches(self) -> None:
        robot = self.robot
        fingers = {f for arm in robot.arms.values() for f in arm.fingers} | {arm.wrist for arm in robot.arms.values()}
        for name, device in self.scene.kitchen.devices.items():
            contacts = contact_points(self.client, robot.body, body_b=device.switch)
            pressed = any(c.link_a in fingers for c in contacts)
            if pressed and not self._pressed[name]:
                self.on[name] = not self.on[name]
            self._pressed[name] = pressed

    def _upright_under(self, point: tuple[float, float, float], frames: dict, exclude: str | None = None) -> str | None:
        """The upright container whose opening is below `point`."""
        best, best_z = None, -math.inf
        for name, (pos, orn) in frames.items():
            obj = self.scene.objects[name]
            if name == exclude or self._tilt(orn) > 0.5:
                continue
            top = pos[2] + obj.type.height
            radius = obj.type.radius * 0.9
            if math.hypot(point[0] - pos[0], point[1] - pos[1]) <= radius and top <= point[2] + 0.02 and top > best_z:
                best, best_z = name, top
        return best

    def _add(self, obj: SimObject, stuff: str, amount: float) -> None:
        """Put content into a container; overflow and water in a colander are lost."""
        if obj.type.drains and stuff == "water":
            self.spilled += amount
            return
        free = max(0.0, obj.type.capacity_l - sum(obj.content.values()))
        taken = min(free, amount)
        if stuff == "water" and taken > 0 and obj.content.get("water", 0.0) > 0:
            obj.temperature = (obj.temperature * obj.content["water"] + self.config["ambient_c"] * taken) / (
                obj.content["water"] + taken)
        obj.content[stuff] = obj.content.get(stuff, 0.0) + taken
        self.spilled += amount - taken

    def _tap(self, step: float, frames: dict, name: str) -> None:
        device = self.scene.kitchen.devices[name]
        target = self._upright_under(device.position, frames)
        amount = device.rate * step
        if target is None:
            self.spilled += amount
        else:
            self._add(self.scene.objects[target], "water", amount)

    def _heated(self, frames: dict) -> dict[str, float]:
        """Power (W) reaching each container standing on a switched-on hot plate."""
        out: dict[str, float] = {}
        for name, device in self.scene.kitchen.devices.items():
            if device.kind != "hot_plate" or not self.on[name]:
                continue
            spec = self.scene.world.furniture_named(name)
            half = min(spec.size[0], spec.size[1]) / 2
            for obj_name, (pos, orn) in frames.items():
                dz = pos[2] - device.position[2]
                if abs(pos[0] - device.position[0]) <= half and abs(pos[1] - device.position[1]) <= half \
                        and -0.01 <= dz <= 0.03 and self._tilt(orn) < 0.2:
                    out[obj_name] = device.rate * self.config["hot_plate_efficiency"]
        return out

    def _thermal(self, obj: SimObject, power: float, step: float) -> None:
        water = obj.content.get("water", 0.0)
        capacity = water * WATER_HEAT + obj.type.mass * POT_HEAT
        ambient, boil = self.config["ambient_c"], self.config["boil_c"]
        net = power - LOSS_W_PER_K * (obj.temperature - ambient)
        temperature = obj.temperature + net * step / capacity
        if water > 1e-4 and temperature >= boil:
            surplus = (temperature - boil) * capacity
            obj.content["water"] = max(0.0, water - surplus / LATENT)
            temperature = boil
        obj.temperature = min(temperature, POT_MAX_C)
        if self.boiling(obj) and obj.content.get("pasta", 0.0) > 0:
            obj.boiled_s += step
            if obj.boiled_s >= self.config["pasta_cook_s"]:
                obj.content["cooked_pasta"] = obj.content.get("cooked_pasta", 0.0) + obj.content.pop("pasta")

    @staticmethod
    def _tilt(orn: tuple[float, ...]) -> float:
        x, y, z, w = orn
        up_z = 1.0 - 2.0 * (x * x + y * y)
        return math.acos(max(-1.0, min(1.0, up_z)))

    def _pour(self, obj: SimObject, frames: dict, step: float) -> None:
        """Tipped containers pour from their lowest rim point into what is under it."""
        if not obj.content or sum(obj.content.values()) <= 1e-6:
            return
        pos, orn = frames[obj.name]
        tilt = self._tilt(orn)
        if tilt < self.config["pour_tilt_rad"]:
            return
        rot = np.array(p.getMatrixFromQuaternion(orn, physicsClientId=self.client)).reshape(3, 3)
        down_local = rot.T @ np.array([0.0, 0.0, -1.0])
        horizontal = np.array([down_local[0], down_local[1]])
        norm = float(np.linalg.norm(horizontal))
        direction = horizontal / norm if norm > 1e-6 else np.array([1.0, 0.0])
        radius = obj.type.radius if obj.type.shape != "box" else 0.5 * min(obj.type.size[0], obj.type.size[1])
        lip_local = np.array([direction[0] * radius, direction[1] * radius, obj.type.height])
        lip = np.array(pos) + rot @ lip_local
        target = self._upright_under(tuple(lip), frames, exclude=obj.name)
        amount = self.config["pour_rate_l_per_s"] * step * min(1.0, (tilt - self.config["pour_tilt_rad"] + 0.3) / 0.3)
        for stuff in sorted(obj.content):
            moved = min(obj.content[stuff], amount)
            if moved <= 0:
                continue
            obj.content[stuff] -= moved
            if obj.content[stuff] <= 1e-6:
                del obj.content[stuff]
            if target is None:
                self.spilled += moved
            else:
                receiver = self.scene.objects[target]
                temperature = obj.temperature
                self._add(receiver, stuff, moved)
                if stuff == "water" and receiver.content.get("water", 0.0) > 0:
                    receiver.temperature = max(receiver.temperature, min(temperature, receiver.temperature + 1.0))
                if stuff == "cooked_pasta" or stuff == "pasta":
                    receiver.boiled_s = max(receiver.boiled_s, obj.boiled_s)
