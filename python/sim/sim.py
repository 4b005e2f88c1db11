"""The simulator: the scene, the robot, the camera, the processes and the faults, composed.

`Sim` builds the layers bottom up (python/sim/README.md, "Layers"): the `Scene` (the
PyBullet client, the kitchen's bodies and names, the clock and the one numpy Generator
seeded from `seed`, so that the same seed gives the same run), the robot, the processes
and the camera on it, then the fault injector and, on request, the geometry oracle, which
act through the hooks and queries those publish. It steps them all at a fixed 1/240 s.
No module of the package imports this one.
"""
from __future__ import annotations

import contextlib
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from .faults import FaultInjector, FaultProfile
from .geometry import GeometryOracle
from .objects import SimObject
from .perception import Camera
from .processes import Processes
from .robot import Robot
from .scene import DT, Scene
from .values import InjectedFault, Percept
from .world import MODELS, load_world


class Sim:
    """A kitchen world with a B21 robot, stepped by the caller."""

    def __init__(self, world: str | Path = MODELS / "kitchen.json", seed: int = 0, gui: bool = False,
                 faults: FaultProfile | None = None) -> None:
        self.seed = seed
        self.scene = scene = Scene(load_world(world), seed, gui)
        # The scene's parts that callers, tests and the ground-truth verification read.
        self.world, self.kitchen, self.objects, self.builder = scene.world, scene.kitchen, scene.objects, scene.builder
        self.dt = scene.dt
        self.step_seconds = 0.0  # wall time inside stepSimulation, for the overhead benchmark
        self.oracle_seconds = 0.0  # wall time answering the knowledge base's geometric questions
        self.robot = Robot(scene, self.world.robot_start)
        scene.name_body(self.robot.model.body, "robot")
        self.processes = Processes(scene, self.robot.model)
        self.camera = Camera(scene, self.robot, self.processes)
        profile = faults if faults is not None else FaultProfile.none()
        self.faults = FaultInjector(scene, self.robot, self.camera, profile)
        self.faults.inject_at_start()

    @property
    def client(self) -> int:
        """The PyBullet client id (-1 once closed)."""
        return self.scene.client

    @property
    def steps(self) -> int:
        """Physics steps since the start."""
        return self.scene.steps

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return self.scene.time

    def step(self, n: int = 1) -> None:
        """Advance n physics steps: controllers, processes, faults, then PyBullet."""
        for _ in range(n):
            self.robot.tick(DT)
            self.processes.tick(DT)
            self.faults.tick(DT)
            t0 = time.perf_counter()
            self.scene.step_physics()
            self.step_seconds += time.perf_counter() - t0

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
        return GeometryOracle(self.scene, self.robot, self.camera, self._oracle_spent)

    def _oracle_spent(self, seconds: float) -> None:
        self.oracle_seconds += seconds

    def add_object(self, name: str, kind: str, position: tuple[float, float, float], yaw: float = 0.0,
                   colour: str | None = None, status: str = "clean") -> SimObject:
        """Place a new object (used by fault injection and by tests)."""
        return self.scene.add_object(name, kind, position, yaw, colour, status)

    def body_name(self, body: int) -> str:
        """The world name of a body id ('unknown' for none)."""
        return self.scene.body_name(body)

    def object_named(self, name: str) -> SimObject:
        """Ground truth of one object (for tests and trial reports, never for plans)."""
        return self.objects[name]

    def part_position(self, name: str) -> float:
        """The joint position of a door (rad) or drawer (m)."""
        return self.scene.part_position(name)

    def handle_position(self, name: str) -> tuple[float, float, float]:
        """World position of the middle of a door's or drawer's handle bar, now."""
        return self.scene.handle_position(name)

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
        self.scene.close()

    def __enter__(self) -> Sim:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
