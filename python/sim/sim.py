"""The simulator: one PyBullet client holding the kitchen, the robot and the processes.

`Sim` owns the client id and passes it on every PyBullet call (there is no module-level
client), steps at a fixed 1/240 s, and draws every random number from one numpy Generator
seeded from `seed`, so that the same seed gives the same run.
"""
from __future__ import annotations

import contextlib
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from .bodies import BodyBuilder
from .faults import FaultInjector, FaultProfile
from .geometry import GeometryOracle
from .kitchen import build_kitchen
from .objects import SimObject, build_object, build_objects
from .perception import Camera
from .processes import Processes
from .robot import Robot
from .values import InjectedFault, Percept
from .world import MODELS, load_world

DT = 1.0 / 240.0
SOLVER_ITERATIONS = 20


class Sim:
    """A kitchen world with a B21 robot, stepped by the caller."""

    def __init__(self, world: str | Path = MODELS / "kitchen.json", seed: int = 0, gui: bool = False,
                 faults: FaultProfile | None = None) -> None:
        self.world = load_world(world)
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        self.dt = DT
        self.steps = 0
        self.step_seconds = 0.0  # wall time inside stepSimulation, for the overhead benchmark
        self.oracle_seconds = 0.0  # wall time answering the knowledge base's geometric questions
        client = self.client
        p.setGravity(0.0, 0.0, -9.81, physicsClientId=client)
        p.setTimeStep(DT, physicsClientId=client)
        p.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS, deterministicOverlappingPairs=1,
                                    physicsClientId=client)
        self.floor = p.createMultiBody(0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client),
                                       physicsClientId=client)
        self.builder = BodyBuilder(client)
        self.kitchen = build_kitchen(self.world, self.builder)
        for part in self.kitchen.parts.values():
            p.changeDynamics(part.body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=client)
        self.objects: dict[str, SimObject] = build_objects(self.world, self.kitchen, self.builder)
        self.obstacles: set[int] = set()
        self._names: dict[int, str] = {body: name for name, body in self.kitchen.bodies.items()}
        self._names.update({b: name for name, bodies in self.kitchen.extra.items() for b in bodies})
        self._names.update({obj.body: obj.name for obj in self.objects.values()})
        self._names.update({d.switch: f"{d.name}_switch" for d in self.kitchen.devices.values()})
        self._names.update({wall: "wall" for wall in self.kitchen.walls})
        self._names[self.floor] = "floor"
        self.robot = Robot(self, self.world.robot_start)
        self._names[self.robot.model.body] = "robot"
        self.processes = Processes(self)
        self.camera = Camera(self)
        self.faults = FaultInjector(self, faults if faults is not None else FaultProfile.none())
        self.faults.inject_at_start()

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return self.steps * DT

    def step(self, n: int = 1) -> None:
        """Advance n physics steps: controllers, processes, faults, then PyBullet."""
        for _ in range(n):
            self.robot.tick(DT)
            self.processes.tick(DT)
            self.faults.tick(DT)
            t0 = time.perf_counter()
            p.stepSimulation(physicsClientId=self.client)
            self.step_seconds += time.perf_counter() - t0
            self.steps += 1

    def run_until_done(self, handles: Any, timeout: float = 30.0) -> None:
        """Step until every given goal handle has ended or `timeout` simulated seconds passed."""
        handles = handles if isinstance(handles, (list, tuple)) else [handles]
        end = self.time + timeout
        while self.time < end and not all(h.done for h in handles):
            self.step(12)

    def perceive(self) -> list[Percept]:
        """What the camera sees now: noisy percepts of visible objects and named parts."""
        return self.camera.perceive()

    def render_camera(self, width: int = 320, height: int = 240) -> np.ndarray:
        """The robot camera's RGB image (TinyRenderer), for slide shows; not used by perception."""
        return self.camera.render(width, height)

    def injected_faults(self) -> list[InjectedFault]:
        """Every fault injected so far."""
        return list(self.faults.log)

    def geometry(self) -> GeometryOracle:
        """The geometric oracle the knowledge base calls through janus."""
        return GeometryOracle(self)

    def add_object(self, name: str, kind: str, position: tuple[float, float, float], yaw: float = 0.0,
                   colour: str | None = None, status: str = "clean") -> SimObject:
        """Place a new object (used by fault injection and by tests)."""
        spec = self.world.types[kind]
        rgba = self.world.colours.get(colour or "", spec.rgba)
        body = build_object(self.builder, spec, position, yaw, rgba)
        obj = SimObject(name, spec, body, colour, status, dict(spec.content), self.world.processes["ambient_c"])
        self.objects[name] = obj
        self._names[body] = name
        return obj

    def body_name(self, body: int) -> str:
        """The world name of a body id ('unknown' for none)."""
        return self._names.get(body, "unknown")

    def object_named(self, name: str) -> SimObject:
        """Ground truth of one object (for tests and trial reports, never for plans)."""
        return self.objects[name]

    def part_position(self, name: str) -> float:
        """The joint position of a door (rad) or drawer (m)."""
        part = self.kitchen.parts[name]
        return float(p.getJointState(part.body, part.joint, physicsClientId=self.client)[0])

    def handle_position(self, name: str) -> tuple[float, float, float]:
        """World position of the middle of a door's or drawer's handle bar, now."""
        part = self.kitchen.parts[name]
        state = p.getLinkState(part.body, part.joint, computeForwardKinematics=True, physicsClientId=self.client)
        position, _ = p.multiplyTransforms(state[4], state[5], part.handle, (0, 0, 0, 1), physicsClientId=self.client)
        return tuple(position)  # type: ignore[return-value]

    @contextlib.contextmanager
    def saved_state(self) -> Iterator[None]:
        """Run a block and then put the physics state back (saveState/restoreState)."""
        state = p.saveState(physicsClientId=self.client)
        base = self.robot.base_pose()
        try:
            yield
        finally:
            p.restoreState(stateId=state, physicsClientId=self.client)
            p.removeState(state, physicsClientId=self.client)
            self.robot.set_base(*base, velocity=(0.0, 0.0, 0.0))

    def close(self) -> None:
        """Disconnect the client."""
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1

    def __enter__(self) -> Sim:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
