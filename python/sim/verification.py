"""Whether a goal holds in the simulator's ground truth, checked after a run.

A trial's success is the executive's own view: the root goal ended as succeeded in the
robot's beliefs. The checks here look at the world instead, apart from the plans and the
beliefs (nothing here is reachable from a plan): a robot that believes a cup on the
table while it lies on the floor fails them. One check per goal name, in ``CHECKS``; a
goal without one is not verified (``None``).

The table-setting check does not use the plan library's cover layout: a person's cover is
the part of the table top in front of the person's seat, nearer that seat's edge than any
other seat's, so that a check and the plans it judges do not share a mistake.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any, Callable

import pybullet as p

COVER_TYPES = ("plate", "cup", "fork", "knife")
COVER_DEPTH = 0.45          # how far into the table a person's cover reaches, m
COVER_HALF_WIDTH = 0.35     # and how far to either side of the seat's middle
UPRIGHT = 0.2               # roll and pitch below this, rad
CLOSED_DOOR = 0.1           # a door nearer than this to closed, rad
CLOSED_DRAWER = 0.02        # a drawer pushed in to within this, m
ON_FLOOR = 0.05             # a thing whose body frame is lower than this lies on the floor, m


@dataclass(frozen=True)
class Verdict:
    """The ground truth's answer and, when it is no, what is wrong."""

    holds: bool
    problems: tuple[str, ...] = ()


def verify_goal(sim: Any, goal: str) -> bool | None:
    """True or False where a check exists for the goal's name, else None."""
    verdict = goal_verdict(sim, goal)
    return None if verdict is None else verdict.holds


def goal_verdict(sim: Any, goal: str) -> Verdict | None:
    """The verdict of the goal's check, with its problems; None without a check."""
    match = re.fullmatch(r"\s*([a-z_][A-Za-z0-9_]*)\s*(?:\((.*)\))?\s*", goal, re.S)
    if match is None:
        return None
    check = CHECKS.get(match.group(1))
    if check is None:
        return None
    problems = check(sim, match.group(2) or "")
    return Verdict(not problems, tuple(problems))


# ---------------------------------------------------------------- ground truth helpers

@dataclass(frozen=True)
class Thing:
    """An object as the simulator has it."""

    name: str
    type: str
    colour: str | None
    x: float
    y: float
    z: float
    roll: float
    pitch: float

    @property
    def upright(self) -> bool:
        return abs(self.roll) < UPRIGHT and abs(self.pitch) < UPRIGHT


def things(sim: Any) -> list[Thing]:
    """Every object of the simulator, where it is and how it is turned."""
    result = []
    for name in sorted(sim.objects):
        obj = sim.objects[name]
        (x, y, z), orientation = p.getBasePositionAndOrientation(obj.body, physicsClientId=sim.client)
        roll, pitch, _ = p.getEulerFromQuaternion(orientation, physicsClientId=sim.client)
        result.append(Thing(name, obj.type.name, obj.colour, x, y, z, roll, pitch))
    return result


def held_things(sim: Any) -> list[str]:
    """What the robot's hands hold."""
    return sorted(sim.body_name(g.body) for g in sim.robot.hands.grasps.values() if not g.articulated)


def open_containers(sim: Any) -> list[str]:
    """Doors and drawers that are not closed."""
    result = []
    for name, part in sorted(sim.kitchen.parts.items()):
        limit = CLOSED_DRAWER if part.kind == "prismatic" else CLOSED_DOOR
        if abs(sim.part_position(name)) > limit:
            result.append(name)
    return result


def local(furniture: Any, x: float, y: float) -> tuple[float, float]:
    """A point in a piece of furniture's frame."""
    fx, fy, yaw = furniture.pose
    dx, dy = x - fx, y - fy
    return math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy


def on_top(furniture: Any, thing: Thing, margin: float = 0.0) -> bool:
    """The thing stands on the furniture's top."""
    u, v = local(furniture, thing.x, thing.y)
    d, w, h = furniture.size
    return abs(u) <= d / 2 + margin and abs(v) <= w / 2 + margin and abs(thing.z - h) < 0.05


def seat_edge(table: Any, side: str) -> tuple[float, float, float, float]:
    """The middle of a seat's table edge and the inward direction, in world coordinates."""
    d, w, _ = table.size
    u, v, nu, nv = {"-y": (0.0, -w / 2, 0.0, 1.0), "+y": (0.0, w / 2, 0.0, -1.0),
                    "-x": (-d / 2, 0.0, 1.0, 0.0), "+x": (d / 2, 0.0, -1.0, 0.0)}[side]
    fx, fy, yaw = table.pose
    c, s = math.cos(yaw), math.sin(yaw)
    return fx + c * u - s * v, fy + s * u + c * v, c * nu - s * nv, s * nu + c * nv


def person_args(text: str) -> list[str]:
    """The names in a Prolog list of atoms, ``[alice, bob]``."""
    match = re.fullmatch(r"\s*\[(.*)\]\s*", text, re.S)
    if match is None:
        return []
    return [name.strip() for name in match.group(1).split(",") if name.strip()]


# ---------------------------------------------------------------- the checks

def check_table_set(sim: Any, args: str) -> list[str]:
    """Each person's plate, cup, fork and knife upright in the person's cover, in the
    person's colour where a clean one of that colour is left (not fallen to the floor);
    every door and drawer closed; the hands empty."""
    raw = sim.world.raw
    persons = {entry["name"]: entry for entry in raw.get("persons", [])}
    names = person_args(args)
    problems: list[str] = []
    if not names:
        return [f"no persons in {args!r}"]
    tables = [f for f in sim.world.furniture if f.type == "table"]
    seats = {seat["name"]: (table, seat["side"]) for table in tables for seat in table.raw.get("seats", [])}
    world_things = things(sim)
    # a thing that lies on the floor is no longer clean (the plans treat it as dirty)
    clean = {o.name for o in sim.world.objects if o.status == "clean"}
    clean_colours = {(t.type, t.colour) for t in world_things if t.name in clean and t.z > ON_FLOOR}
    for name in names:
        person = persons.get(name)
        if person is None or person.get("seat") not in seats:
            problems.append(f"{name}: no seat")
            continue
        table, side = seats[person["seat"]]
        colour = person.get("prefers", {}).get("colour")
        for kind in COVER_TYPES:
            there = [t for t in world_things if t.type == kind and on_top(table, t)
                     and _in_cover(table, side, seats, t) and t.upright]
            if not there:
                problems.append(f"{name}: no {kind} upright in the cover")
            elif (colour is not None and (kind, colour) in clean_colours
                  and not any(t.colour == colour for t in there)):
                problems.append(f"{name}: the {kind} is {there[0].colour}, not {colour}")
    problems += [f"{part} is open" for part in open_containers(sim)]
    problems += [f"a hand holds {thing}" for thing in held_things(sim)]
    return problems


def _in_cover(table: Any, side: str, seats: dict[str, tuple[Any, str]], thing: Thing) -> bool:
    """The thing lies in the part of the table in front of the seat on ``side``."""
    ex, ey, nx, ny = seat_edge(table, side)
    dx, dy = thing.x - ex, thing.y - ey
    inward, lateral = dx * nx + dy * ny, -dx * ny + dy * nx
    if not (0.0 <= inward <= COVER_DEPTH and abs(lateral) <= COVER_HALF_WIDTH):
        return False
    mine = math.hypot(dx, dy)
    for other_table, other_side in seats.values():
        if other_table is table and other_side != side:
            ox, oy, _, _ = seat_edge(table, other_side)
            if math.hypot(thing.x - ox, thing.y - oy) < mine:
                return False
    return True


def check_pasta_boiled(sim: Any, args: str) -> list[str]:
    """Cooked pasta in a colander, no raw pasta left there, the hot plate off."""
    problems: list[str] = []
    colanders = [o for o in sim.objects.values() if o.type.name == "colander"]
    if not any(o.content.get("cooked_pasta", 0.0) > 0.4 for o in colanders):
        problems.append("no colander holds the cooked pasta")
    if any(o.content.get("pasta", 0.0) > 0.05 for o in colanders):
        problems.append("raw pasta in the colander")
    for name, device in sorted(sim.kitchen.devices.items()):
        if device.kind == "hot_plate" and sim.processes.is_on(name):
            problems.append(f"{name} is on")
    problems += [f"a hand holds {thing}" for thing in held_things(sim)]
    return problems


def check_placed(sim: Any, args: str) -> list[str]:
    """A thing of the entity's type stands on, or lies in, the place the location
    designator names (``type(T)`` and ``on(F)`` or ``in(F)`` are read from the terms)."""
    types = re.findall(r"\btype\((\w+)\)", args)
    places = re.findall(r"\b(on|in)\((\w+)\)", args)
    if not types or not places:
        return [f"cannot read a type and a place from {args!r}"]
    kind = types[0]
    relation, where = places[-1]
    furniture = {f.name: f for f in sim.world.furniture}
    spec = furniture.get(where) or next((f for f in sim.world.furniture if f.type == where), None)
    if spec is None:
        return [f"no place {where!r}"]
    held = set(held_things(sim))
    for thing in things(sim):
        if thing.type != kind or thing.name in held:
            continue
        if relation == "on" and on_top(spec, thing, margin=0.02) and thing.upright:
            return []
        if relation == "in":
            u, v = local(spec, thing.x, thing.y)
            d, w, _ = spec.size
            if abs(u) <= d / 2 and abs(v) <= w / 2:
                return []
    return [f"no {kind} {relation} {where}"]


CHECKS: dict[str, Callable[[Any, str], list[str]]] = {
    "set_the_table": check_table_set,
    "boil_pasta": check_pasta_boiled,
    "entity_placed_at_location": check_placed,
}
