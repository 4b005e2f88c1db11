"""Building the movable objects (crockery, cutlery, pot, colander, pasta) from the catalogue.

Each object is one dynamic body of primitives at its catalogue size and mass. Where it
starts is given relative to the furniture it is on or in (a shelf of the cupboard, the
drawer, the worktop top). `SimObject` is the simulator's ground-truth record of one object,
including the container state the processes update.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import pybullet as p

from .bodies import BodyBuilder, Shape, box, cylinder, open_cylinder, plate
from .kitchen import Kitchen, local_to_world
from .world import ObjectSpec, ObjectType, WorldSpec


@dataclass
class SimObject:
    """Ground truth of one object: its body, kind, visible properties, container state."""

    name: str
    type: ObjectType
    body: int
    colour: str | None
    status: str
    content: dict[str, float] = field(default_factory=dict)
    temperature: float = 20.0
    boiled_s: float = 0.0

    @property
    def fill_level(self) -> float:
        """The fraction of the capacity taken by the content (pasta counts 1 l per kg)."""
        if not self.type.is_container:
            return 0.0
        return min(1.0, sum(self.content.values()) / self.type.capacity_l)


def shapes_of(kind: ObjectType) -> list[Shape]:
    """The primitives of an object type in its body frame (bottom centre)."""
    size = kind.size
    if kind.shape == "box":
        shapes = [box((size[0], size[1], size[2]), (0.0, 0.0, size[2] / 2))]
    elif kind.shape == "cylinder":
        shapes = [cylinder(size[0], size[1], (0.0, 0.0, size[1] / 2))]
    elif kind.shape == "open_cylinder":
        shapes = open_cylinder(size[0], size[1], size[2])
    else:
        shapes = plate(size[0], size[1], size[2])
    for x, y, z, length in kind.handles:
        shapes.append(box((0.025, length, 0.02), (x, y, z)))
    return shapes


def build_object(builder: BodyBuilder, kind: ObjectType, position: tuple[float, float, float], yaw: float,
                 rgba: tuple[float, ...]) -> int:
    """A dynamic body of `kind` standing at `position`, allowed to sleep when at rest."""
    body = builder.build(position, yaw, shapes_of(kind), mass=kind.mass, rgba=rgba)
    client = builder.client
    p.changeDynamics(body, -1, lateralFriction=0.8, spinningFriction=0.001, rollingFriction=0.0005,
                     restitution=0.0, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=client)
    return body


def start_position(world: WorldSpec, kitchen: Kitchen, spec: ObjectSpec) -> tuple[tuple[float, float, float], float]:
    """Where an object starts: on its support's top, on a shelf, or in the drawer."""
    support = world.furniture_named(spec.support)
    fwd, lat = spec.offset
    yaw = support.pose[2]
    if support.type == "drawer":
        x, y = local_to_world(support, fwd, lat)
        return (x, y, support.raw["height"] - support.size[2] / 2 + 0.012), yaw
    x, y = local_to_world(support, fwd, lat)
    if spec.shelf is not None:
        z = float(support.raw["shelves"][spec.shelf])
    else:
        z = support.size[2]
    return (x, y, z + 0.002), yaw


def build_objects(world: WorldSpec, kitchen: Kitchen, builder: BodyBuilder) -> dict[str, SimObject]:
    """Every object of the world description, by name."""
    objects = {}
    for spec in world.objects:
        kind = world.types[spec.type]
        position, yaw = start_position(world, kitchen, spec)
        rgba = world.colours.get(spec.colour or "", kind.rgba)
        body = build_object(builder, kind, position, yaw, rgba)
        objects[spec.name] = SimObject(spec.name, kind, body, spec.colour, spec.status, dict(kind.content),
                                       world.processes["ambient_c"])
    return objects
