"""The scene: one PyBullet client holding the kitchen and its objects, their names, the
clock and the random generator.

It is the bottom layer of the simulator: the robot, the camera and the processes take the
scene and nothing above it (python/sim/README.md, "Layers"). The scene owns the client id
and passes it on every PyBullet call (there is no module-level client), counts the fixed
1/240 s physics steps, and holds the one numpy Generator seeded from `seed` that every
random draw comes from, so that the same seed gives the same run. (`collision_world.Scene`
is another thing: the arm planner's python-fcl copy of the bodies.)
"""
from __future__ import annotations

import numpy as np
import pybullet as p

from .bodies import BodyBuilder
from .kitchen import build_kitchen
from .objects import SimObject, build_object, build_objects
from .world import WorldSpec

DT = 1.0 / 240.0
SOLVER_ITERATIONS = 20
# The floor is a slab under the room and a metre beyond its walls, its top at z = 0: a
# box, not a plane, since a plane's bounds are unbounded and put every link and every
# shape of every object into a narrow-phase pair with it in every step (about half the
# physics time of a kitchen at rest).
FLOOR_BEYOND = 1.0
FLOOR_THICKNESS = 0.2


class Scene:
    """The kitchen's bodies in one PyBullet client, named, with the clock and the generator."""

    def __init__(self, world: WorldSpec, seed: int, gui: bool) -> None:
        self.world = world
        self.rng = np.random.default_rng(seed)
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        self.dt = DT
        self.steps = 0
        client = self.client
        p.setGravity(0.0, 0.0, -9.81, physicsClientId=client)
        p.setTimeStep(DT, physicsClientId=client)
        p.setPhysicsEngineParameter(numSolverIterations=SOLVER_ITERATIONS, deterministicOverlappingPairs=1,
                                    physicsClientId=client)
        self.floor = self._floor(world)
        self.builder = BodyBuilder(client)
        self.kitchen = build_kitchen(world, self.builder)
        for part in self.kitchen.parts.values():
            p.changeDynamics(part.body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=client)
        self.objects: dict[str, SimObject] = build_objects(world, self.kitchen, self.builder)
        self.obstacles: set[int] = set()
        self._names: dict[int, str] = {body: name for name, body in self.kitchen.bodies.items()}
        self._names.update({b: name for name, bodies in self.kitchen.extra.items() for b in bodies})
        self._names.update({obj.body: obj.name for obj in self.objects.values()})
        self._names.update({d.switch: f"{d.name}_switch" for d in self.kitchen.devices.values()})
        self._names.update({wall: "wall" for wall in self.kitchen.walls})
        self._names[self.floor] = "floor"

    def _floor(self, world: WorldSpec) -> int:
        """The floor slab: the room's floor and FLOOR_BEYOND around it, top at z = 0."""
        width, depth = world.room_size
        half = [width / 2 + FLOOR_BEYOND, depth / 2 + FLOOR_BEYOND, FLOOR_THICKNESS / 2]
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        return p.createMultiBody(0, shape, basePosition=[width / 2, depth / 2, -FLOOR_THICKNESS / 2],
                                 physicsClientId=self.client)

    @property
    def time(self) -> float:
        """Simulated seconds since the start."""
        return self.steps * DT

    def step_physics(self) -> None:
        """One PyBullet step; the clock advances by DT."""
        p.stepSimulation(physicsClientId=self.client)
        self.steps += 1

    def name_body(self, body: int, name: str) -> None:
        """Give a body built outside the scene (the robot) its world name."""
        self._names[body] = name

    def body_name(self, body: int) -> str:
        """The world name of a body id ('unknown' for none)."""
        return self._names.get(body, "unknown")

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

    def close(self) -> None:
        """Disconnect the client."""
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1
