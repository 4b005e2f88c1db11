"""Building PyBullet bodies out of box and cylinder primitives.

Furniture and objects are compounds of cheap primitives (boxes and cylinders): a cup or a
pot is a bottom disc plus wall slabs, so it is open and can hold things, while its
collision shapes stay cheap. Every box is recorded as a `BoxRecord` so that the base path
planner can project furniture, doors and obstacles onto the floor without asking PyBullet.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import pybullet as p


@dataclass(frozen=True)
class Shape:
    """A primitive in a link frame: 'box' with half extents, or 'cylinder' (radius, length)."""

    kind: str
    dims: tuple[float, ...]
    position: tuple[float, float, float]
    yaw: float = 0.0


@dataclass
class LinkSpec:
    """A moving link of a multibody: its shapes, mass and joint to the base."""

    name: str
    shapes: list[Shape]
    mass: float
    joint_type: int
    joint_position: tuple[float, float, float]
    joint_axis: tuple[float, float, float]
    rgba: tuple[float, ...] = (0.8, 0.75, 0.65, 1.0)


@dataclass(frozen=True)
class BoxRecord:
    """A box of a built body, for floor-plan projection (half extents in the link frame)."""

    body: int
    link: int
    half: tuple[float, float, float]
    position: tuple[float, float, float]
    yaw: float


# PyBullet keeps at most this many shapes of a compound collision shape and drops the
# rest without a word (MAX_COMPOUND_COLLISION_SHAPES of its shared-memory commands).
MAX_COMPOUND_SHAPES = 16


@dataclass
class BodyBuilder:
    """Creates multibodies in one client and remembers their boxes."""

    client: int
    boxes: list[BoxRecord] = field(default_factory=list)
    # For a fixed body of more shapes than one compound holds: the further bodies that
    # hold the rest, at the same pose (body id -> their ids).
    overflow: dict[int, list[int]] = field(default_factory=dict)

    def _arrays(self, shapes: list[Shape]) -> tuple[int, int]:
        """Compound collision and visual shapes (colours are set on the body afterwards:
        createVisualShapeArray with rgbaColors crashes for more than about 15 shapes)."""
        kinds, halves, radii, lengths, positions, orns = [], [], [], [], [], []
        for s in shapes:
            box = s.kind == "box"
            kinds.append(p.GEOM_BOX if box else p.GEOM_CYLINDER)
            halves.append(list(s.dims) if box else [0.0, 0.0, 0.0])
            radii.append(0.0 if box else s.dims[0])
            lengths.append(0.0 if box else s.dims[1])
            positions.append(list(s.position))
            orns.append(list(p.getQuaternionFromEuler([0.0, 0.0, s.yaw])))
        collision = p.createCollisionShapeArray(
            kinds, radii=radii, halfExtents=halves, lengths=lengths, collisionFramePositions=positions,
            collisionFrameOrientations=orns, physicsClientId=self.client)
        visual = p.createVisualShapeArray(
            kinds, radii=radii, halfExtents=halves, lengths=lengths, visualFramePositions=positions,
            visualFrameOrientations=orns, physicsClientId=self.client)
        return collision, visual

    def build(self, position: tuple[float, float, float], yaw: float, shapes: list[Shape],
              mass: float = 0.0, links: list[LinkSpec] | None = None,
              rgba: tuple[float, ...] = (0.8, 0.75, 0.65, 1.0)) -> int:
        """A body at (position, yaw) made of `shapes` (base) and optional jointed links."""
        links = links or []
        if len(shapes) > MAX_COMPOUND_SHAPES:
            if mass or links:
                raise ValueError(f"a moving or jointed body of {len(shapes)} shapes: at most "
                                 f"{MAX_COMPOUND_SHAPES} fit in one compound")
            head, rest = shapes[:MAX_COMPOUND_SHAPES], shapes[MAX_COMPOUND_SHAPES:]
            body = self.build(position, yaw, head, rgba=rgba)
            self.overflow[body] = [self.build(position, yaw, rest[k:k + MAX_COMPOUND_SHAPES], rgba=rgba)
                                   for k in range(0, len(rest), MAX_COMPOUND_SHAPES)]
            return body
        collision, visual = self._arrays(shapes) if shapes else (-1, -1)
        link_shapes = [self._arrays(link.shapes) if link.shapes else (-1, -1) for link in links]
        body = p.createMultiBody(
            baseMass=mass, baseCollisionShapeIndex=collision, baseVisualShapeIndex=visual,
            basePosition=position, baseOrientation=p.getQuaternionFromEuler([0.0, 0.0, yaw]),
            linkMasses=[link.mass for link in links],
            linkCollisionShapeIndices=[c for c, _ in link_shapes],
            linkVisualShapeIndices=[v for _, v in link_shapes],
            linkPositions=[link.joint_position for link in links],
            linkOrientations=[[0, 0, 0, 1]] * len(links),
            linkInertialFramePositions=[[0, 0, 0]] * len(links),
            linkInertialFrameOrientations=[[0, 0, 0, 1]] * len(links),
            linkParentIndices=[0] * len(links),
            linkJointTypes=[link.joint_type for link in links],
            linkJointAxis=[link.joint_axis for link in links],
            useMaximalCoordinates=False, physicsClientId=self.client)
        p.changeVisualShape(body, -1, rgbaColor=list(rgba), physicsClientId=self.client)
        for index, link in enumerate(links):
            p.changeVisualShape(body, index, rgbaColor=list(link.rgba), physicsClientId=self.client)
        for s in shapes:
            if s.kind == "box":
                self.boxes.append(BoxRecord(body, -1, s.dims, s.position, s.yaw))  # type: ignore[arg-type]
        for index, link in enumerate(links):
            for s in link.shapes:
                if s.kind == "box":
                    self.boxes.append(BoxRecord(body, index, s.dims, s.position, s.yaw))  # type: ignore[arg-type]
        return body


def box(size: tuple[float, float, float], centre: tuple[float, float, float], yaw: float = 0.0) -> Shape:
    """A box of full `size` centred at `centre`."""
    return Shape("box", (size[0] / 2, size[1] / 2, size[2] / 2), centre, yaw)


def cylinder(radius: float, length: float, centre: tuple[float, float, float]) -> Shape:
    """An upright cylinder centred at `centre`."""
    return Shape("cylinder", (radius, length), centre)


def open_cylinder(radius: float, height: float, wall: float, slabs: int = 10) -> list[Shape]:
    """A container: a bottom disc and `slabs` wall boxes on a ring, frame at the bottom centre.

    The wall slabs start half way up the disc: only the disc touches what the container
    stands on (one contact manifold instead of one per slab, most of a resting cup's
    physics cost), and there is no gap between the disc and the wall."""
    shapes = [cylinder(radius, wall * 2, (0.0, 0.0, wall))]
    chord = 2 * radius * math.tan(math.pi / slabs) + wall
    for i in range(slabs):
        angle = 2 * math.pi * i / slabs
        r = radius - wall / 2
        shapes.append(box((wall, chord, height - wall), (r * math.cos(angle), r * math.sin(angle),
                                                          (height + wall) / 2), angle))
    return shapes


def plate(radius: float, height: float, wall: float, slabs: int = 12) -> list[Shape]:
    """A plate: a thin disc of the plate's whole radius with a low rim of `slabs` boxes on
    its edge, the rim starting half way up the disc so that only the disc touches what the
    plate stands on (as in `open_cylinder`), and no finger closing on the rim gets under it."""
    shapes = [cylinder(radius, wall, (0.0, 0.0, wall / 2))]
    chord = 2 * radius * math.tan(math.pi / slabs) + wall / 2
    for i in range(slabs):
        angle = 2 * math.pi * i / slabs
        r = radius - wall / 2
        shapes.append(box((wall, chord, height - wall / 2), (r * math.cos(angle), r * math.sin(angle),
                                                              (height + wall / 2) / 2), angle))
    return shapes


def hollow_box(size: tuple[float, float, float], wall: float, open_top: bool = True) -> list[Shape]:
    """A box with walls of thickness `wall`, open at the top, frame at the bottom centre."""
    d, w, h = size
    shapes = [box((d, w, wall), (0.0, 0.0, wall / 2)),
              box((wall, w, h), (d / 2 - wall / 2, 0.0, h / 2)), box((wall, w, h), (-d / 2 + wall / 2, 0.0, h / 2)),
              box((d, wall, h), (0.0, w / 2 - wall / 2, h / 2)), box((d, wall, h), (0.0, -w / 2 + wall / 2, h / 2))]
    if not open_top:
        shapes.append(box((d, w, wall), (0.0, 0.0, h - wall / 2)))
    return shapes
