"""Building the kitchen: walls and furniture, with real joints for doors and the drawer.

Furniture is built in its own frame (origin on the floor at its pose, +x out of its
front) from boxes. The cupboard door and the dishwasher door are revolute links, the drawer
is a prismatic link in the worktop; each carries a vertical handle bar that a gripper can
hold in a side grasp. The tap and the hot plate have push switches (separate static
bodies, so that a fingertip contact is cheap to test).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import pybullet as p

from .bodies import BodyBuilder, LinkSpec, Shape, box, hollow_box
from .world import FurnitureSpec, WorldSpec

WOOD = (0.75, 0.6, 0.45, 1.0)
WHITE = (0.92, 0.92, 0.9, 1.0)
STEEL = (0.7, 0.72, 0.75, 1.0)
BOARD = 0.02
TOP = 0.04
BASIN_WALL = 0.01
HANDLE_STANDOFF = 0.05


@dataclass(frozen=True)
class Articulated:
    """A door or drawer: the joint, its range and the handle in the moving link's frame."""

    name: str
    furniture: str
    body: int
    joint: int
    kind: str
    range: tuple[float, float]
    handle: tuple[float, float, float]


@dataclass(frozen=True)
class Device:
    """A switchable device (tap, hot plate): its switch body and where it acts."""

    name: str
    kind: str
    switch: int
    position: tuple[float, float, float]
    rate: float


@dataclass
class Kitchen:
    """The built kitchen: body ids by furniture name, articulated parts, devices, boards."""

    bodies: dict[str, int] = field(default_factory=dict)
    parts: dict[str, Articulated] = field(default_factory=dict)
    devices: dict[str, Device] = field(default_factory=dict)
    walls: list[int] = field(default_factory=list)
    # Bodies holding the shapes of a piece of furniture beyond one compound's (bodies.py).
    extra: dict[str, list[int]] = field(default_factory=dict)

    def static_bodies(self) -> list[int]:
        """Every furniture and wall body (the base planner's and arm checker's obstacles)."""
        return [*self.bodies.values(), *(b for bs in self.extra.values() for b in bs), *self.walls,
                *(d.switch for d in self.devices.values())]


def local_to_world(spec: FurnitureSpec, x: float, y: float) -> tuple[float, float]:
    """A point in a furniture's floor frame, in world coordinates."""
    px, py, yaw = spec.pose
    c, s = math.cos(yaw), math.sin(yaw)
    return px + c * x - s * y, py + s * x + c * y


def world_to_local(spec: FurnitureSpec, x: float, y: float) -> tuple[float, float]:
    """A world point in a furniture's floor frame."""
    px, py, yaw = spec.pose
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = x - px, y - py
    return c * dx + s * dy, -s * dx + c * dy


def _handle(x: float, y: float, z: float, length: float = 0.14) -> list[Shape]:
    """A vertical bar standing off a front face at local x, with two short posts."""
    return [box((0.02, 0.02, length), (x + HANDLE_STANDOFF, y, z)),
            box((HANDLE_STANDOFF, 0.015, 0.015), (x + HANDLE_STANDOFF / 2, y, z + length / 2 - 0.01)),
            box((HANDLE_STANDOFF, 0.015, 0.015), (x + HANDLE_STANDOFF / 2, y, z - length / 2 + 0.01))]


def _table(spec: FurnitureSpec) -> list[Shape]:
    d, w, h = spec.size
    shapes = [box((d, w, TOP), (0.0, 0.0, h - TOP / 2))]
    for sx in (-1, 1):
        for sy in (-1, 1):
            shapes.append(box((0.05, 0.05, h - TOP), (sx * (d / 2 - 0.06), sy * (w / 2 - 0.06), (h - TOP) / 2)))
    return shapes


def _worktop(spec: FurnitureSpec, world: WorldSpec) -> list[Shape]:
    """The carcass, cut around the cavity of each drawer and the basin of each sink."""
    d, w, h = spec.size
    body_h = h - TOP
    holes, cuts = [], []
    for other in world.furniture:
        if other.type == "sink" and other.raw.get("on") == spec.name:
            cx, cy = world_to_local(spec, other.pose[0], other.pose[1])
            holes.append((cx, cy, other.size[0], other.size[1], other.size[2]))
            cuts.append((cy, other.size[1], h - other.size[2], body_h, cx, other.size[0]))
        if other.type == "drawer" and other.raw.get("in") == spec.name:
            _, cy = world_to_local(spec, other.pose[0], other.pose[1])
            ch = other.size[2] + 0.02
            cz = other.raw["height"]
            cuts.append((cy, other.size[1] + 0.02, cz - ch / 2, cz + ch / 2, None, 0.0))
    shapes: list[Shape] = []
    # The top slab, cut around sink holes along the width, with strips in front and behind.
    edges = sorted([(-w / 2, -w / 2)] + [(cy - hw / 2, cy + hw / 2) for _, cy, _, hw, _ in holes] + [(w / 2, w / 2)])
    for (_, left), (right, _) in zip(edges, edges[1:]):
        if right - left > 1e-6:
            shapes.append(box((d, right - left, TOP), (0.0, (left + right) / 2, h - TOP / 2)))
    for cx, cy, hd, hw, depth in holes:
        front, back = cx + hd / 2, cx - hd / 2
        shapes.append(box((d / 2 - front, hw, TOP), ((front + d / 2) / 2, cy, h - TOP / 2)))
        shapes.append(box((back + d / 2, hw, TOP), ((back - d / 2) / 2, cy, h - TOP / 2)))
        # The basin's floor lies below its depth, so that what stands in it stands at the
        # depth the world file gives (the semantic map's bottom of the sink).
        shapes += [Shape(s.kind, s.dims, (s.position[0] + cx, s.position[1] + cy, s.position[2] + h - depth - BASIN_WALL),
                         s.yaw)
                   for s in hollow_box((hd, hw, depth - TOP + BASIN_WALL), BASIN_WALL)]
    # The carcass below the top: full blocks between the cuts, and around each cut.
    spans = sorted([(-w / 2, -w / 2)] + [(c[0] - c[1] / 2, c[0] + c[1] / 2) for c in cuts] + [(w / 2, w / 2)])
    for (_, left), (right, _) in zip(spans, spans[1:]):
        if right - left > 1e-6:
            shapes.append(box((d, right - left, body_h), (0.0, (left + right) / 2, body_h / 2)))
    for cy, cw, bottom, top, cx, cd in cuts:
        shapes.append(box((d, cw, bottom), (0.0, cy, bottom / 2)))
        if top < body_h - 1e-6:
            shapes.append(box((d, cw, body_h - top), (0.0, cy, (top + body_h) / 2)))
        if cx is None:
            shapes.append(box((0.05, cw, top - bottom), (-d / 2 + 0.025, cy, (top + bottom) / 2)))
        else:
            front, back = cx + cd / 2, cx - cd / 2
            shapes.append(box((d / 2 - front, cw, top - bottom), ((front + d / 2) / 2, cy, (top + bottom) / 2)))
            shapes.append(box((back + d / 2, cw, top - bottom), ((back - d / 2) / 2, cy, (top + bottom) / 2)))
    return shapes


def _cabinet(spec: FurnitureSpec) -> list[Shape]:
    """Back, sides, top, a solid plinth below the first board, and the boards."""
    d, w, h = spec.size
    shelves = spec.raw["shelves"]
    plinth = shelves[0] if spec.type == "cupboard" else 0.06
    shapes = [box((BOARD, w, h), (-d / 2 + BOARD / 2, 0.0, h / 2)),
              box((d, BOARD, h), (0.0, w / 2 - BOARD / 2, h / 2)), box((d, BOARD, h), (0.0, -w / 2 + BOARD / 2, h / 2)),
              box((d, w, BOARD), (0.0, 0.0, h - BOARD / 2)), box((d, w, plinth), (0.0, 0.0, plinth / 2))]
    for level in shelves:
        if level > plinth + 1e-6:
            shapes.append(box((d - BOARD, w - 2 * BOARD, BOARD), (BOARD / 2, 0.0, level - BOARD / 2)))
    return shapes


def _door(spec: FurnitureSpec) -> tuple[LinkSpec, tuple[float, float, float], str]:
    """The door link of a cupboard (hinge at one side) or dishwasher (hinge at the bottom)."""
    d, w, h = spec.size
    door = spec.raw["door"]
    hinge = door.get("hinge", "right")
    t = 0.02
    if hinge == "bottom":
        bottom = 0.06
        height = h - bottom
        shapes = [box((t, w - 0.01, height), (t / 2, 0.0, height / 2))]
        handle = (t + HANDLE_STANDOFF, w / 2 - 0.1, height - 0.12)
        shapes += _handle(t, handle[1], handle[2], 0.12)
        link = LinkSpec(door["name"], shapes, 4.0, p.JOINT_REVOLUTE, (d / 2, 0.0, bottom), (0.0, 1.0, 0.0), WHITE)
        return link, handle, "revolute"
    sign = 1.0 if hinge == "right" else -1.0
    bottom = spec.raw["shelves"][0] - 0.03
    height = h - bottom
    shapes = [box((t, w - 0.01, height), (t / 2, -sign * w / 2, height / 2))]
    handle = (t + HANDLE_STANDOFF, -sign * (w - 0.06), 1.0 - bottom)
    shapes += _handle(t, handle[1], handle[2])
    axis = (0.0, 0.0, sign)
    link = LinkSpec(door["name"], shapes, 3.0, p.JOINT_REVOLUTE, (d / 2, sign * w / 2, bottom), axis, WOOD)
    return link, handle, "revolute"


def _drawer(spec: FurnitureSpec) -> tuple[list[Shape], LinkSpec, tuple[float, float, float]]:
    """The drawer as a prismatic link of a static anchor just in front of the worktop face.

    The link frame is on the back of the front panel; the box reaches back into the cavity.
    """
    d, w, hgt = spec.size
    t = 0.02
    shapes = [Shape(s.kind, s.dims, (s.position[0] - (d - t) / 2, s.position[1], s.position[2] - hgt / 2), s.yaw)
              for s in hollow_box((d - t, w, hgt - 0.01), 0.01)]
    # The front panel overlaps the worktop face around the cavity by 2.5 cm below and 4.5 cm
    # above, so that no line of sight slips over its top edge into a closed drawer.
    shapes.append(box((t, w + 0.06, hgt + 0.07), (t / 2, 0.0, 0.01)))
    handle = (t + HANDLE_STANDOFF, 0.0, 0.0)
    shapes += _handle(t, 0.0, 0.0, 0.09)
    link = LinkSpec(spec.name, shapes, 1.5, p.JOINT_PRISMATIC, (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), WOOD)
    anchor = [box((0.01, 0.01, 0.01), (-0.3, 0.0, 0.0))]
    return anchor, link, handle


def build_kitchen(world: WorldSpec, builder: BodyBuilder) -> Kitchen:
    """Create walls and furniture in the builder's client."""
    kitchen = Kitchen()
    client = builder.client
    sx, sy = world.room_size
    t, hw = world.wall_thickness, world.wall_height
    for centre, size in (((sx / 2, -t / 2), (sx + 2 * t, t)), ((sx / 2, sy + t / 2), (sx + 2 * t, t)),
                         ((-t / 2, sy / 2), (t, sy)), ((sx + t / 2, sy / 2), (t, sy))):
        kitchen.walls.append(builder.build((centre[0], centre[1], 0.0), 0.0,
                                           [box((size[0], size[1], hw), (0.0, 0.0, hw / 2))], rgba=WHITE))
    for spec in world.furniture:
        x, y, yaw = spec.pose
        d, w, h = spec.size
        if spec.type == "table":
            kitchen.bodies[spec.name] = builder.build((x, y, 0.0), yaw, _table(spec), rgba=WOOD)
        elif spec.type == "worktop":
            kitchen.bodies[spec.name] = builder.build((x, y, 0.0), yaw, _worktop(spec, world), rgba=WHITE)
        elif spec.type in ("cupboard", "dishwasher") and "door" not in spec.raw:
            # Open shelving: the cabinet without a door.
            kitchen.bodies[spec.name] = builder.build((x, y, 0.0), yaw, _cabinet(spec), rgba=WOOD)
        elif spec.type in ("cupboard", "dishwasher"):
            link, handle, kind = _door(spec)
            body = builder.build((x, y, 0.0), yaw, _cabinet(spec), links=[link], rgba=WOOD if spec.type == "cupboard" else STEEL)
            kitchen.bodies[spec.name] = body
            door = spec.raw["door"]
            rng = door["articulation"]["range"]
            kitchen.parts[door["name"]] = Articulated(door["name"], spec.name, body, 0, kind, (rng[0], rng[1]), handle)
        elif spec.type == "drawer":
            anchor, link, handle = _drawer(spec)
            fx, fy = local_to_world(spec, d / 2 + 0.003, 0.0)
            body = builder.build((fx, fy, spec.raw["height"]), yaw, anchor, links=[link], rgba=WOOD)
            kitchen.bodies[spec.name] = body
            rng = spec.raw["articulation"]["range"]
            kitchen.parts[spec.name] = Articulated(spec.name, spec.name, body, 0, "prismatic", (rng[0], rng[1]), handle)
        elif spec.type == "sink":
            tap = spec.raw["tap"]
            back_x, back_y = local_to_world(spec, -d / 2 - 0.05, 0.0)
            spout_x, spout_y = local_to_world(spec, -d / 2 + 0.1, 0.0)
            top = world.furniture_named(spec.raw["on"]).size[2]
            yaw_s = spec.pose[2]
            tap_body = builder.build((back_x, back_y, top), yaw_s,
                                     [box((0.04, 0.04, 0.3), (0.0, 0.0, 0.15)), box((0.17, 0.03, 0.03), (0.085, 0.0, 0.3))],
                                     rgba=STEEL)
            kitchen.bodies[tap["name"] + "_spout"] = tap_body
            sw_x, sw_y = local_to_world(spec, d / 2 - 0.08, -w / 2 - 0.12)
            switch = builder.build((sw_x, sw_y, top), yaw_s, [box((0.05, 0.05, 0.03), (0.0, 0.0, 0.015))],
                                   rgba=(0.2, 0.3, 0.9, 1.0))
            kitchen.devices[tap["name"]] = Device(tap["name"], "tap", switch, (spout_x, spout_y, top + 0.28),
                                                  float(tap["flow_l_per_s"]))
        elif spec.type == "hot_plate":
            top = world.furniture_named(spec.raw["on"]).size[2]
            body = builder.build((x, y, top), yaw, [box((d, w, h), (0.0, 0.0, h / 2))], rgba=(0.15, 0.15, 0.15, 1.0))
            kitchen.bodies[spec.name] = body
            sw_x, sw_y = local_to_world(spec, d / 2 - 0.03, w / 2 + 0.07)
            switch = builder.build((sw_x, sw_y, top), yaw, [box((0.05, 0.05, 0.03), (0.0, 0.0, 0.015))],
                                   rgba=(0.9, 0.2, 0.1, 1.0))
            kitchen.devices[spec.name] = Device(spec.name, "hot_plate", switch, (x, y, top + h), float(spec.raw["power_w"]))
    for part in kitchen.parts.values():
        p.setJointMotorControl2(part.body, part.joint, p.VELOCITY_CONTROL, targetVelocity=0.0, force=2.0,
                                physicsClientId=client)
        p.changeDynamics(part.body, part.joint, jointDamping=0.5, physicsClientId=client)
    kitchen.extra = {name: builder.overflow[body] for name, body in kitchen.bodies.items()
                     if body in builder.overflow}
    return kitchen
