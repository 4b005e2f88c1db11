"""Fault injection from a JSON profile, seeded, with a log of everything injected.

Faults (keys of the profile; python/sim/README.md lists the defaults):
  slip             a grasped object slips from the hand some time after the grasp
  perception       pose noise on every percept, misdetections (a visible thing not reported)
  sticky_door      a door or drawer that does not move on the first pull
  wet_gripper      a hand is wet at the start: its grasps slip until `gripper_dry`
  littered_spot    an extra object on a cover location of the table
  blocked_passage  an obstacle on the floor at one of the given positions

The injector changes the scene itself (objects, obstacles, door motors) and acts on the
robot and the camera only through what they publish: the hands' grasp hooks and drying
time, the camera's pose noise and misdetection hooks (`Holding`, `Sensor`).
"""
from __future__ import annotations

import copy
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import pybullet as p

from .gripper import Grasp, Hands
from .scene import Scene
from .values import InjectedFault, PoseNoise
from .world import MODELS, read_json

DEFAULT_PATH = MODELS / "faults" / "default.json"
SCHEMA: dict[str, dict[str, type | tuple[type, ...]]] = {
    "slip": {"probability": (int, float), "delay_s": list},
    "perception": {"pose_noise_m": (int, float), "yaw_noise_rad": (int, float), "misdetection": (int, float)},
    "sticky_door": {"probability": (int, float), "doors": list},
    "wet_gripper": {"probability": (int, float), "dry_s": (int, float)},
    "littered_spot": {"probability": (int, float), "type": str, "colour": str, "status": str},
    "blocked_passage": {"probability": (int, float), "type": str, "positions": list},
}
NONE: dict[str, dict[str, Any]] = {
    "slip": {"probability": 0.0, "delay_s": [0.3, 2.0]},
    "perception": {"pose_noise_m": 0.0, "yaw_noise_rad": 0.0, "misdetection": 0.0},
    "sticky_door": {"probability": 0.0, "doors": []},
    "wet_gripper": {"probability": 0.0, "dry_s": 3.0},
    "littered_spot": {"probability": 0.0, "type": "cup", "colour": "yellow", "status": "dirty"},
    "blocked_passage": {"probability": 0.0, "type": "obstacle", "positions": []},
}


class FaultProfileError(ValueError):
    """A fault profile that cannot be used; names the file and the entry."""


@dataclass(frozen=True)
class FaultProfile:
    """Fault rates: one dict of settings per fault kind (see SCHEMA)."""

    settings: dict[str, dict[str, Any]]
    source: str = "none"

    @classmethod
    def none(cls) -> FaultProfile:
        """No faults, no noise."""
        return cls(copy.deepcopy(NONE), "none")

    @classmethod
    def default(cls) -> FaultProfile:
        """The profile in models/faults/default.json."""
        return cls.load(DEFAULT_PATH)

    @classmethod
    def load(cls, path: str | Path) -> FaultProfile:
        """Read and validate a profile; keys left out take the no-fault values."""
        path = Path(path)
        data = read_json(path, FaultProfileError)
        settings = copy.deepcopy(NONE)
        for kind, entry in data.items():
            if kind == "comment":
                continue
            if kind not in SCHEMA:
                raise FaultProfileError(f"{path}: unknown fault '{kind}' (one of {', '.join(SCHEMA)})")
            if not isinstance(entry, dict):
                raise FaultProfileError(f"{path}: {kind}: must be an object")
            for key, value in entry.items():
                if key not in SCHEMA[kind]:
                    raise FaultProfileError(f"{path}: {kind}: unknown key '{key}' (one of {', '.join(SCHEMA[kind])})")
                expected = SCHEMA[kind][key]
                if not isinstance(value, expected) or isinstance(value, bool):
                    raise FaultProfileError(f"{path}: {kind}: '{key}' has the wrong type: {value!r}")
                if key in ("probability", "misdetection") and not 0.0 <= value <= 1.0:
                    raise FaultProfileError(f"{path}: {kind}: '{key}' must be within 0..1, got {value}")
                if key in ("pose_noise_m", "yaw_noise_rad", "dry_s") and value < 0:
                    raise FaultProfileError(f"{path}: {kind}: '{key}' must not be negative, got {value}")
                settings[kind][key] = value
        delay = settings["slip"]["delay_s"]
        if len(delay) != 2 or not 0 <= delay[0] <= delay[1]:
            raise FaultProfileError(f"{path}: slip: 'delay_s' must be [min, max] seconds, got {delay!r}")
        for k, pos in enumerate(settings["blocked_passage"]["positions"]):
            if not (isinstance(pos, list) and len(pos) == 2 and all(isinstance(v, (int, float)) for v in pos)):
                raise FaultProfileError(f"{path}: blocked_passage: positions[{k}] must be [x, y], got {pos!r}")
        return cls(settings, str(path))

    def with_overrides(self, **changes: dict[str, Any]) -> FaultProfile:
        """A copy with some settings replaced, e.g. with_overrides(slip={"probability": 1.0})."""
        settings = copy.deepcopy(self.settings)
        for kind, entry in changes.items():
            if kind not in SCHEMA:
                raise FaultProfileError(f"override: unknown fault '{kind}'")
            settings[kind].update(entry)
        return FaultProfile(settings, self.source + "+overrides")


class Holding(Protocol):
    """What the injector needs of the robot: its hands, and a way to make one lose what it holds."""

    hands: Hands

    def lose(self, hand: str, reason: str) -> None: ...


class Sensor(Protocol):
    """What the injector needs of the camera: its pose noise and its misdetection hooks."""

    pose_noise: PoseNoise
    misdetection_hooks: list[Callable[[str], bool]]


class FaultInjector:
    """Injects the faults of a profile into one scene, its robot and its camera, and logs them."""

    def __init__(self, scene: Scene, robot: Holding, camera: Sensor, profile: FaultProfile) -> None:
        self.scene = scene
        self.robot = robot
        self.profile = profile
        self.log: list[InjectedFault] = []
        s = profile.settings["perception"]
        self.misdetection = float(s["misdetection"])
        self.sticky: dict[str, bool] = {}
        self._pulled: dict[str, bool] = {}
        robot.hands.grasp_hooks.append(self._on_grasp)
        robot.hands.dry_seconds = float(profile.settings["wet_gripper"]["dry_s"])
        camera.pose_noise = PoseNoise(float(s["pose_noise_m"]), float(s["yaw_noise_rad"]))
        camera.misdetection_hooks.append(self._misdetects)

    def record(self, kind: str, **detail: Any) -> None:
        """Log one injected fault at the current time."""
        self.log.append(InjectedFault(kind, self.scene.time, detail))

    def _chance(self, kind: str) -> bool:
        return bool(self.scene.rng.random() < float(self.profile.settings[kind]["probability"]))

    def inject_at_start(self) -> None:
        """Faults that are part of the world from the beginning, in a fixed order."""
        scene, settings = self.scene, self.profile.settings
        for door in settings["sticky_door"]["doors"]:
            if door in scene.kitchen.parts and self._chance("sticky_door"):
                self.stick(door)
        for hand in ("left", "right"):
            if self._chance("wet_gripper"):
                self.robot.hands.wet[hand] = True
                self.record("wet_gripper", hand=hand)
        if self._chance("littered_spot"):
            self.litter()
        passage = settings["blocked_passage"]
        if passage["positions"] and self._chance("blocked_passage"):
            x, y = passage["positions"][int(scene.rng.integers(len(passage["positions"])))]
            self.block(float(x), float(y))

    def stick(self, door: str) -> None:
        """Make a door or drawer hold fast until the first pull on it has ended."""
        part = self.scene.kitchen.parts[door]
        p.setJointMotorControl2(part.body, part.joint, p.VELOCITY_CONTROL, targetVelocity=0.0, force=1e5,
                                physicsClientId=self.scene.client)
        self.sticky[door] = True
        self._pulled[door] = False
        self.record("sticky_door", door=door)

    def litter(self) -> None:
        """Put an extra object on the cover location of a random seat of a table."""
        scene, entry = self.scene, self.profile.settings["littered_spot"]
        seats = [(f, seat) for f in scene.world.furniture if f.type == "table" for seat in f.raw.get("seats", [])]
        if not seats:
            return
        table, seat = seats[int(scene.rng.integers(len(seats)))]
        x, y, _ = table.pose
        d, w, h = table.size
        side = seat["side"]
        offset = {"-y": (0.0, -w / 2 + 0.15), "+y": (0.0, w / 2 - 0.15), "-x": (-d / 2 + 0.15, 0.0),
                  "+x": (d / 2 - 0.15, 0.0)}[side]
        name = f"litter_{len(self.log)}"
        scene.add_object(name, entry["type"], (x + offset[0], y + offset[1], h + 0.002), 0.0, entry["colour"],
                         entry["status"])
        self.record("littered_spot", seat=seat["name"], object=name, position=[x + offset[0], y + offset[1]])

    def block(self, x: float, y: float) -> None:
        """Put an obstacle on the floor at (x, y)."""
        scene = self.scene
        kind = self.profile.settings["blocked_passage"]["type"]
        obj = scene.add_object(f"obstacle_{len(self.log)}", kind, (x, y, 0.001))
        scene.obstacles.add(obj.body)
        self.record("blocked_passage", position=[x, y], object=obj.name)

    def _on_grasp(self, hand: str, grasp: Grasp) -> None:
        """A grasp hook: schedule a slip of a grasped object."""
        if grasp.articulated:
            return
        if self._chance("slip"):
            lo, hi = self.profile.settings["slip"]["delay_s"]
            grasp.slip_at = self.scene.time + float(self.scene.rng.uniform(lo, hi))

    def _misdetects(self, what: str) -> bool:
        """A misdetection hook: whether the camera misses a thing it sees (logged)."""
        if self.misdetection > 0 and self.scene.rng.random() < self.misdetection:
            self.record("misdetection", what=what)
            return True
        return False

    def tick(self, dt: float) -> None:
        """Let scheduled slips happen; free sticky doors after their first pull."""
        scene, hands = self.scene, self.robot.hands
        for hand, grasp in list(hands.grasps.items()):
            if grasp.slip_at is not None and scene.time >= grasp.slip_at:
                name = scene.body_name(grasp.body)
                self.robot.lose(hand, "slipped")
                self.record("slip", hand=hand, object=name)
        for door, stuck in self.sticky.items():
            if not stuck:
                continue
            part = scene.kitchen.parts[door]
            held = any(g.articulated and g.body == part.body for g in hands.grasps.values())
            if held:
                self._pulled[door] = True
            elif self._pulled[door]:
                self.sticky[door] = False
                p.setJointMotorControl2(part.body, part.joint, p.VELOCITY_CONTROL, targetVelocity=0.0, force=2.0,
                                        physicsClientId=scene.client)
