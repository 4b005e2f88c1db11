"""Loading and validating the world description (models/kitchen.json, models/objects.json).

The simulator builds everything from these two files, so a mistake in them must stop the
build with a message that names the file and the entry, not with a KeyError deep inside
PyBullet code. Everything here is plain data; building bodies is `kitchen.py`'s job.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

MODELS = Path(__file__).resolve().parents[2] / "models"
FURNITURE_TYPES = ("table", "worktop", "sink", "hot_plate", "drawer", "cupboard", "dishwasher")
SHAPES = {"box": 3, "cylinder": 2, "open_cylinder": 3, "plate": 3}


class WorldError(ValueError):
    """A world description or object catalogue that cannot be built; names file and entry."""


def read_json(path: Path, error: type[ValueError]) -> dict[str, Any]:
    """Parse a JSON file, turning a syntax error into `error` with the file and line."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise error(f"{path}: cannot read: {exc.strerror}") from exc
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise error(f"{path}:{exc.lineno}:{exc.colno}: JSON syntax error: {exc.msg}") from exc
    if not isinstance(data, dict):
        raise error(f"{path}: top level must be an object")
    return data


@dataclass(frozen=True)
class ObjectType:
    """Geometry, mass and container data of one kind of object."""

    name: str
    shape: str
    size: tuple[float, ...]
    mass: float
    rgba: tuple[float, ...]
    handles: tuple[tuple[float, float, float, float], ...] = ()
    capacity_l: float = 0.0
    drains: bool = False
    content: dict[str, float] = field(default_factory=dict)

    @property
    def is_container(self) -> bool:
        """Containers hold contents (water, pasta) tracked by the process model."""
        return self.capacity_l > 0.0

    @property
    def height(self) -> float:
        """Height of the body above its frame (the centre of its bottom face)."""
        return self.size[2] if self.shape == "box" else self.size[1]

    @property
    def radius(self) -> float:
        """Radius of the footprint: a cylinder's radius or a box's half diagonal."""
        if self.shape == "box":
            return 0.5 * float((self.size[0] ** 2 + self.size[1] ** 2) ** 0.5)
        return self.size[0]


@dataclass(frozen=True)
class FurnitureSpec:
    """One furniture entry; `raw` keeps every key for the parts that need more."""

    name: str
    type: str
    pose: tuple[float, float, float]
    size: tuple[float, float, float]
    raw: dict[str, Any]


@dataclass(frozen=True)
class ObjectSpec:
    """One object placed in the world at the start."""

    name: str
    type: str
    support: str
    relation: str
    shelf: int | None
    offset: tuple[float, float]
    colour: str | None
    status: str


@dataclass(frozen=True)
class WorldSpec:
    """The validated world description."""

    path: Path
    room_size: tuple[float, float]
    wall_height: float
    wall_thickness: float
    robot_model: Path
    robot_start: tuple[float, float, float]
    furniture: tuple[FurnitureSpec, ...]
    objects: tuple[ObjectSpec, ...]
    types: dict[str, ObjectType]
    colours: dict[str, tuple[float, ...]]
    processes: dict[str, float]
    raw: dict[str, Any]

    def furniture_named(self, name: str) -> FurnitureSpec:
        """The furniture entry called `name` (KeyError if there is none)."""
        for spec in self.furniture:
            if spec.name == name:
                return spec
        raise KeyError(name)


PROCESS_DEFAULTS = {"ambient_c": 20.0, "boil_c": 100.0, "pasta_cook_s": 480.0,
                    "hot_plate_efficiency": 0.7, "pour_rate_l_per_s": 0.3, "pour_tilt_rad": 1.75}


class _Checker:
    """Reads keys out of JSON entries and raises WorldError naming file and entry."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def fail(self, where: str, message: str) -> WorldError:
        return WorldError(f"{self.path}: {where}: {message}")

    def key(self, entry: Any, key: str, where: str) -> Any:
        if not isinstance(entry, dict):
            raise self.fail(where, "must be an object")
        if key not in entry:
            raise self.fail(where, f"missing key '{key}'")
        return entry[key]

    def numbers(self, entry: Any, key: str, where: str, count: int) -> tuple[float, ...]:
        value = self.key(entry, key, where)
        if (not isinstance(value, list) or len(value) != count
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
            raise self.fail(where, f"'{key}' must be a list of {count} numbers, got {value!r}")
        return tuple(float(v) for v in value)

    def number(self, entry: Any, key: str, where: str, positive: bool = True) -> float:
        value = self.key(entry, key, where)
        if not isinstance(value, (int, float)) or isinstance(value, bool) or (positive and value <= 0):
            raise self.fail(where, f"'{key}' must be a {'positive ' if positive else ''}number, got {value!r}")
        return float(value)

    def text(self, entry: Any, key: str, where: str) -> str:
        value = self.key(entry, key, where)
        if not isinstance(value, str) or not value:
            raise self.fail(where, f"'{key}' must be a non-empty string, got {value!r}")
        return value


def load_catalogue(path: Path) -> tuple[dict[str, ObjectType], dict[str, tuple[float, ...]]]:
    """Read the object catalogue (models/objects.json): types and named colours."""
    data = read_json(path, WorldError)
    check = _Checker(path)
    types_raw = check.key(data, "types", "top level")
    if not isinstance(types_raw, dict):
        raise check.fail("types", "must be an object")
    types: dict[str, ObjectType] = {}
    for name, entry in types_raw.items():
        where = f"types '{name}'"
        shape = check.text(entry, "shape", where)
        if shape not in SHAPES:
            raise check.fail(where, f"unknown shape '{shape}' (one of {', '.join(SHAPES)})")
        size = check.numbers(entry, "size", where, SHAPES[shape])
        if min(size) <= 0:
            raise check.fail(where, "'size' values must be positive")
        handles = tuple(tuple(float(v) for v in h) for h in entry.get("handles", []))
        if any(len(h) != 4 for h in handles):
            raise check.fail(where, "'handles' entries must be [x, y, z, length]")
        container = entry.get("container", {})
        types[name] = ObjectType(
            name=name, shape=shape, size=size, mass=check.number(entry, "mass", where),
            rgba=tuple(entry.get("rgba", [0.7, 0.7, 0.7, 1.0])), handles=handles,  # type: ignore[arg-type]
            capacity_l=float(container.get("capacity_l", 0.0)), drains=bool(container.get("drains", False)),
            content={k: float(v) for k, v in container.get("content", {}).items()})
    colours = {k: tuple(float(c) for c in v) for k, v in data.get("colours", {}).items()}
    return types, colours


def _furniture(check: _Checker, index: int, entry: Any, names: set[str]) -> FurnitureSpec:
    label = entry.get("name", "?") if isinstance(entry, dict) else "?"
    where = f"furniture[{index}] '{label}'"
    name = check.text(entry, "name", where)
    kind = check.text(entry, "type", where)
    if kind not in FURNITURE_TYPES:
        raise check.fail(where, f"unknown type '{kind}' (one of {', '.join(FURNITURE_TYPES)})")
    pose = check.numbers(entry, "pose", where, 3)
    size = check.numbers(entry, "size", where, 3)
    if min(size) <= 0:
        raise check.fail(where, "'size' values must be positive")
    for relation in ("on", "in"):
        if relation in entry and entry[relation] not in names:
            raise check.fail(where, f"'{relation}' names unknown furniture '{entry[relation]}'")
    if kind == "drawer":
        check.number(entry, "height", where)
        check.numbers(check.key(entry, "articulation", where), "range", where + " articulation", 2)
    if kind == "dishwasher" or kind == "cupboard" and "door" in entry:   # a cupboard may be open shelving
        door = check.key(entry, "door", where)
        check.text(door, "name", where + " door")
        check.numbers(check.key(door, "articulation", where + " door"), "range", where + " door articulation", 2)
    if kind in ("cupboard", "dishwasher"):
        shelves = check.key(entry, "shelves", where)
        if not isinstance(shelves, list) or not shelves or not all(0 < s < size[2] for s in shelves):
            raise check.fail(where, f"'shelves' must list board heights inside the height {size[2]}")
    if kind == "sink":
        check.number(check.key(entry, "tap", where), "flow_l_per_s", where + " tap")
    if kind == "hot_plate":
        check.number(entry, "power_w", where)
    return FurnitureSpec(name=name, type=kind, pose=pose, size=size, raw=entry)  # type: ignore[arg-type]


def _object(check: _Checker, index: int, entry: Any, world: dict[str, FurnitureSpec],
            types: dict[str, ObjectType]) -> ObjectSpec:
    label = entry.get("name", "?") if isinstance(entry, dict) else "?"
    where = f"objects[{index}] '{label}'"
    name = check.text(entry, "name", where)
    kind = check.text(entry, "type", where)
    if kind not in types:
        raise check.fail(where, f"unknown object type '{kind}' (not in the object catalogue)")
    relation = "in" if "in" in entry else "on"
    support = check.text(entry, relation, where)
    if support not in world:
        raise check.fail(where, f"'{relation}' names unknown furniture '{support}'")
    shelf = entry.get("shelf")
    shelves = world[support].raw.get("shelves")
    if shelves is not None:
        if not isinstance(shelf, int) or not 0 <= shelf < len(shelves):
            raise check.fail(where, f"'shelf' must index the {len(shelves)} shelves of '{support}', got {shelf!r}")
    offset = check.numbers(entry, "offset", where, 2)
    return ObjectSpec(name=name, type=kind, support=support, relation=relation, shelf=shelf,
                      offset=offset, colour=entry.get("colour"), status=entry.get("status", "clean"))  # type: ignore[arg-type]


def load_world(path: str | Path, catalogue: str | Path | None = None) -> WorldSpec:
    """Read and validate a world description; raise WorldError naming file and entry."""
    path = Path(path)
    data = read_json(path, WorldError)
    check = _Checker(path)
    types, colours = load_catalogue(Path(catalogue) if catalogue else path.parent / "objects.json")
    room = check.key(data, "room", "top level")
    robot = check.key(data, "robot", "top level")
    furniture_raw = check.key(data, "furniture", "top level")
    if not isinstance(furniture_raw, list):
        raise check.fail("furniture", "must be a list")
    names = {e.get("name") for e in furniture_raw if isinstance(e, dict)}
    furniture = tuple(_furniture(check, i, e, names) for i, e in enumerate(furniture_raw))
    by_name = {f.name: f for f in furniture}
    objects_raw = data.get("objects", [])
    objects = tuple(_object(check, i, e, by_name, types) for i, e in enumerate(objects_raw))
    seen: set[str] = set()
    for spec in (*furniture, *objects):
        if spec.name in seen:
            raise check.fail(f"'{spec.name}'", "name used twice")
        seen.add(spec.name)
    model_name = check.text(robot, "model", "robot")
    model = path.parent / model_name
    if not model.exists():
        model = MODELS / model_name
    if not model.exists():
        raise check.fail("robot", f"model '{model_name}' not found next to the file or in {MODELS}")
    processes = dict(PROCESS_DEFAULTS)
    for key, value in data.get("processes", {}).items():
        if key not in PROCESS_DEFAULTS:
            raise check.fail("processes", f"unknown key '{key}' (one of {', '.join(PROCESS_DEFAULTS)})")
        processes[key] = check.number(data["processes"], key, "processes")
    return WorldSpec(
        path=path, room_size=check.numbers(room, "size", "room", 2),  # type: ignore[arg-type]
        wall_height=check.number(room, "wall_height", "room"),
        wall_thickness=check.number(room, "wall_thickness", "room"),
        robot_model=model, robot_start=check.numbers(robot, "start", "robot", 3),  # type: ignore[arg-type]
        furniture=furniture, objects=objects, types=types, colours=colours,
        processes=processes, raw=data)
