"""The arm planner's collision world in python-fcl: one arm, and what its hand holds,
against every other body of the scene.

The solids are built from what the PyBullet bodies are built from: the scene's from the
collision shapes PyBullet holds (`getCollisionShapeData`: boxes, cylinders, spheres,
capsules, planes), the robot's from its URDF's collision elements (PyBullet holds URDF
cylinders as convex meshes it does not report). The scene's solids move only when their bodies do: `Scene.sync()`
reads every body's pose, moves the solids of those that moved, and counts the changes in
`version`, so that answers computed for one version of the scene can be kept until
something moves.

A check asks what a whole-scene contact query asked, with its tolerances grown into the
solids rather than read off contact distances: against bodies that do not move under
physics (furniture, walls, the floor) the arm's solids are grown by `margin` (closer than
that is a collision); loose things (crockery, a fallen obstacle) it may brush, sinking up
to `touch_depth` into them (the shrunk solids), as its fingers may into what they touched
when the query began, while its other links keep the margin from that; a held thing
collides where it sinks more than `held_depth` into something.
Bodies play their part for one query (`Query`): the held body is left out of the
obstacles, the touched ones get their own broad phase, and the held body must not sink
into the robot's own base and torso (`RobotBody`). A planned motion is first sought with
the stricter test `Query.clear_of_loose`: the arm keeping `arm_clearance` from every loose
thing, and the held body, grown by `carry_clearance`, touching none either.
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import fcl
import numpy as np
import pybullet as p

from .values import LinkPose

POSE_TOLERANCE = 1e-5  # a smaller change of a position (m) or quaternion entry is no move
SLAB_DEPTH = 1.0  # a plane becomes a slab this thick under it (FCL's Halfspace has
SLAB_WIDTH = 1000.0  # unbounded bounds, so every solid would reach the narrow phase)
CLEARANCE_LIMIT = 0.1
IDENTITY = LinkPose((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))


@dataclass(frozen=True)
class Tolerances:
    """How close an arm and what it holds may come to things (see the module docstring).
    A held body's contact whose normal on the other body, towards the held one, has a
    z-component below `pressed_down` does not count."""

    margin: float
    touch_depth: float
    held_depth: float
    pressed_down: float
    carry_clearance: float = 0.0
    arm_clearance: float = 0.0


@dataclass(frozen=True)
class Solid:
    """One collision shape of a link: its FCL geometry and its pose in the link's inertial
    frame (the frame PyBullet reports base and link poses in)."""

    link: int
    geometry: fcl.CollisionGeometry
    local: LinkPose


def compose(outer: LinkPose, inner: LinkPose) -> LinkPose:
    """`inner`, given in the frame `outer`, in the frame `outer` is given in."""
    return LinkPose(*p.multiplyTransforms(outer.position, outer.orientation, inner.position, inner.orientation))


def transform(position: Sequence[float], orientation: Sequence[float]) -> fcl.Transform:
    """The FCL transform of a PyBullet pose (FCL's quaternions are w, x, y, z)."""
    x, y, z, w = orientation
    return fcl.Transform(np.array((w, x, y, z)), np.array(position))


def put(obj: fcl.CollisionObject, pose: LinkPose) -> None:
    """Move an FCL object to a PyBullet pose."""
    obj.setTransform(transform(pose.position, pose.orientation))


def _frames(solids: Sequence[Solid]) -> tuple[list[tuple[int, LinkPose]], list[int]]:
    """The distinct frames (link, pose in it) of `solids` and, per solid, its frame's
    index: copies of one shape grown by different amounts share a frame, so that one
    transform, worked out once, places them all."""
    frames: list[tuple[int, LinkPose]] = []
    index: dict[tuple[int, LinkPose], int] = {}
    of = []
    for solid in solids:
        key = (solid.link, solid.local)
        if key not in index:
            index[key] = len(frames)
            frames.append(key)
        of.append(index[key])
    return frames, of


def _geometry(kind: int, dims: Sequence[float], grow: float) -> tuple[fcl.CollisionGeometry, LinkPose]:
    """FCL geometry of one PyBullet collision shape grown by `grow` on every side (negative:
    shrunk), and its pose in the shape's frame."""
    def size(value: float) -> float:
        return max(float(value), 1e-4)
    if kind == p.GEOM_BOX:
        return fcl.Box(*(size(d + 2 * grow) for d in dims)), IDENTITY
    if kind == p.GEOM_SPHERE:
        return fcl.Sphere(size(dims[0] + grow)), IDENTITY
    if kind == p.GEOM_CYLINDER:   # dims: length, radius
        return fcl.Cylinder(size(dims[1] + grow), size(dims[0] + 2 * grow)), IDENTITY
    if kind == p.GEOM_CAPSULE:
        return fcl.Capsule(size(dims[1] + grow), size(dims[0])), IDENTITY
    if kind == p.GEOM_PLANE:      # dims: the normal; the plane passes through the frame
        normal = np.asarray(dims, dtype=float) / np.linalg.norm(dims)
        axis = np.cross((0.0, 0.0, 1.0), normal)
        turn = (p.getQuaternionFromAxisAngle(axis.tolist(), math.acos(max(-1.0, min(1.0, normal[2]))))
                if np.linalg.norm(axis) > 1e-9 else (0.0, 0.0, 0.0, 1.0) if normal[2] > 0 else (1.0, 0.0, 0.0, 0.0))
        centre = tuple(float(v) for v in normal * (grow - SLAB_DEPTH / 2))
        return fcl.Box(SLAB_WIDTH, SLAB_WIDTH, SLAB_DEPTH), LinkPose(centre, tuple(turn))  # type: ignore[arg-type]
    # PyBullet reports no file or vertices of a mesh, so a mesh cannot be rebuilt from the body.
    raise ValueError(f"no FCL geometry for PyBullet shape type {kind}: the planner's world takes "
                     "boxes, spheres, cylinders, capsules and planes")


def solids_of(client: int, body: int, link: int, grow: float = 0.0) -> list[Solid]:
    """The solids of one link (-1: the base) of a body, grown by `grow` metres."""
    out = []
    for shape in p.getCollisionShapeData(body, link, physicsClientId=client):
        geometry, inner = _geometry(shape[2], shape[3], grow)
        out.append(Solid(link, geometry, compose(LinkPose(tuple(shape[5]), tuple(shape[6])), inner)))
    return out


def link_poses(client: int, body: int, links: Sequence[int]) -> dict[int, LinkPose]:
    """World poses of a body's base (-1) and links, by link index: the inertial frames,
    which collision shapes are given in."""
    out = {}
    if -1 in links:
        out[-1] = LinkPose(*p.getBasePositionAndOrientation(body, physicsClientId=client))
    moving = [link for link in links if link >= 0]
    if moving:
        states = p.getLinkStates(body, moving, computeForwardKinematics=True, physicsClientId=client)
        for link, state in zip(moving, states):
            out[link] = LinkPose(state[0], state[1])
    return out


def urdf_solids(path: Path, links: Mapping[str, int], grow: float = 0.0) -> list[Solid]:
    """The collision elements of a URDF's links (by name, of those in `links`, which gives
    their indices) as solids in their link frames, grown by `grow` metres."""
    kinds = {"box": (p.GEOM_BOX, lambda g: [float(v) for v in g.get("size", "").split()]),
             "sphere": (p.GEOM_SPHERE, lambda g: [float(g.get("radius", 0))]),
             "cylinder": (p.GEOM_CYLINDER, lambda g: [float(g.get("length", 0)), float(g.get("radius", 0))]),
             "capsule": (p.GEOM_CAPSULE, lambda g: [float(g.get("length", 0)), float(g.get("radius", 0))])}
    out = []
    for link in ET.parse(path).getroot().iter("link"):
        if link.get("name") not in links:
            continue
        for element in link.iter("collision"):
            origin = element.find("origin")
            xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
            rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
            geometry = element.find("geometry")
            shape = geometry[0] if geometry is not None and len(geometry) else None
            if shape is None or shape.tag not in kinds:
                raise ValueError(f"{path}: link {link.get('name')}: the planner's world takes "
                                 f"{', '.join(kinds)} collision geometry, not {getattr(shape, 'tag', 'none')}")
            kind, dims = kinds[shape.tag]
            solid, inner = _geometry(kind, dims(shape), grow)
            local = LinkPose(tuple(xyz), tuple(p.getQuaternionFromEuler(rpy)))  # type: ignore[arg-type]
            out.append(Solid(links[link.get("name")], solid, compose(local, inner)))
    return out


def _manager(objects: Iterable[fcl.CollisionObject]) -> fcl.DynamicAABBTreeCollisionManager:
    manager = fcl.DynamicAABBTreeCollisionManager()
    manager.registerObjects(list(objects))
    manager.setup()
    return manager


def _first_collision(o1: fcl.CollisionObject, o2: fcl.CollisionObject, data: fcl.CollisionData) -> bool:
    """A broad-phase callback that stops at the first pair in collision."""
    data.done = bool(fcl.collide(o1, o2, data.request, data.result))
    return data.done


def collide(a: fcl.DynamicAABBTreeCollisionManager, b: fcl.DynamicAABBTreeCollisionManager) -> bool:
    """Whether any object of `a` collides with any of `b`."""
    data = fcl.CollisionData()
    a.collide(b, data, _first_collision)
    return data.result.is_collision


@dataclass
class _Body:
    """The FCL objects of one scene body and the pose they were last put at."""

    solids: list[Solid]
    objects: list[fcl.CollisionObject]
    links: tuple[int, ...]
    fixed: bool   # its base has no mass: physics does not move it (its links may move)
    pose: tuple[int, ...] = ()


@dataclass
class Scene:
    """Every body of a client but the robot as FCL objects, kept at the bodies' poses."""

    client: int
    robot: int
    static: frozenset[int] = frozenset()
    version: int = 0
    bodies: dict[int, _Body] = field(default_factory=dict)
    _fixed: tuple[int, fcl.DynamicAABBTreeCollisionManager] | None = None

    def _add(self, body: int) -> None:
        links = range(-1, p.getNumJoints(body, physicsClientId=self.client))
        solids = [s for link in links for s in solids_of(self.client, body, link)]
        objects = [fcl.CollisionObject(s.geometry, fcl.Transform()) for s in solids]
        fixed = p.getDynamicsInfo(body, -1, physicsClientId=self.client)[0] == 0.0
        self.bodies[body] = _Body(solids, objects, tuple(sorted({s.link for s in solids})), fixed)

    def sync(self, static: frozenset[int]) -> None:
        """Put the solids where the bodies are now, `static` the furniture and walls; count
        a change in `version`."""
        if static != self.static:
            self.static, self._fixed = static, None
            self.version += 1
        present = {p.getBodyUniqueId(i, physicsClientId=self.client)
                   for i in range(p.getNumBodies(physicsClientId=self.client))} - {self.robot}
        changed = present != set(self.bodies)
        for body in set(self.bodies) - present:
            del self.bodies[body]
        for body in sorted(present - set(self.bodies)):
            self._add(body)
        for body, entry in self.bodies.items():
            if not entry.objects:
                continue
            poses = link_poses(self.client, body, entry.links)
            pose = tuple(round(v / POSE_TOLERANCE) for link in entry.links for part in poses[link] for v in part)
            if pose == entry.pose:
                continue
            entry.pose = pose
            for solid, obj in zip(entry.solids, entry.objects):
                put(obj, compose(poses[solid.link], solid.local))
            changed = True
        if changed:
            self.version += 1

    def objects(self, bodies: Iterable[int]) -> list[fcl.CollisionObject]:
        return [obj for body in bodies if body in self.bodies for obj in self.bodies[body].objects]

    def solids(self, body: int) -> list[Solid]:
        return self.bodies[body].solids if body in self.bodies else []

    def fixed(self) -> fcl.DynamicAABBTreeCollisionManager:
        """The static bodies (furniture, walls) in one broad phase, for clearances."""
        if self._fixed is None or self._fixed[0] != self.version:
            self._fixed = (self.version, _manager(self.objects(sorted(self.static))))
        return self._fixed[1]


class ArmSolids:
    """The solids of one arm's links, read from the robot's URDF, grown by the margin,
    shrunk by the touch depth and grown by the arm clearance; `place()` puts them where the
    (teleported) joints put the links (the clearance solids only when `clear()` asks for
    them: most checks do not)."""

    def __init__(self, client: int, robot: int, urdf: Path, names: Mapping[str, int], links: Iterable[int],
                 fingers: Iterable[int], tolerances: Tolerances) -> None:
        self.client, self.robot = client, robot
        arm, fingers = set(links), set(fingers)
        named = {name: link for name, link in names.items() if link in arm}
        grown, shrunk = urdf_solids(urdf, named, tolerances.margin), urdf_solids(urdf, named, -tolerances.touch_depth)
        self.solids = grown + shrunk
        self.links = tuple(sorted({s.link for s in self.solids}))
        self.objects = [fcl.CollisionObject(s.geometry, fcl.Transform()) for s in self.solids]
        self.grown = _manager(self.objects[:len(grown)])
        self.shrunk = _manager(self.objects[len(grown):])
        self.palm = _manager(o for s, o in zip(grown, self.objects) if s.link not in fingers)
        self.fingertips = _manager(o for s, o in zip(shrunk, self.objects[len(grown):]) if s.link in fingers)
        self.clear_solids = urdf_solids(urdf, named, tolerances.arm_clearance)
        self.clear_objects = [fcl.CollisionObject(s.geometry, fcl.Transform()) for s in self.clear_solids]
        self._clear = _manager(self.clear_objects)
        self._frames, frame_of = _frames([*self.solids, *self.clear_solids])
        self._frame_of, self._clear_frame_of = frame_of[:len(self.solids)], frame_of[len(self.solids):]
        self._placed: list[fcl.Transform] = []
        self._clear_placed = False

    def place(self, wrist: int | None = None) -> LinkPose | None:
        """Move the solids to where the teleported joints put the links; with `wrist`, that
        link's pose (its URDF link frame, which a held thing is fixed to)."""
        links = self.links if wrist is None or wrist in self.links else (*self.links, wrist)
        states = dict(zip(links, p.getLinkStates(self.robot, links, computeForwardKinematics=True,
                                                 physicsClientId=self.client)))
        placed = []
        for link, local in self._frames:
            state = states[link]
            placed.append(transform(*p.multiplyTransforms(state[4], state[5], *local)))
        for obj, frame in zip(self.objects, self._frame_of):
            obj.setTransform(placed[frame])
        for manager in (self.grown, self.shrunk, self.palm, self.fingertips):
            manager.update()
        self._placed, self._clear_placed = placed, False
        return None if wrist is None else LinkPose(states[wrist][4], states[wrist][5])

    def clear(self) -> fcl.DynamicAABBTreeCollisionManager:
        """The solids grown by the arm clearance, where the last `place()` put the links."""
        if not self._clear_placed:
            for obj, frame in zip(self.clear_objects, self._clear_frame_of):
                obj.setTransform(self._placed[frame])
            self._clear.update()
            self._clear_placed = True
        return self._clear


class RobotBody:
    """The solids of the robot's base link (base, torso, mast), read from its URDF: a
    thing held in a hand collides with them under physics (the arms themselves do not:
    the robot is simulated without self-collision)."""

    def __init__(self, client: int, robot: int, urdf: Path, base_link: str = "base_link") -> None:
        self.client, self.robot = client, robot
        self.solids = urdf_solids(urdf, {base_link: -1})
        self.objects = [fcl.CollisionObject(s.geometry, fcl.Transform()) for s in self.solids]
        self.manager = _manager(self.objects)

    def place(self) -> None:
        """Put the solids where the base stands now."""
        base = LinkPose(*p.getBasePositionAndOrientation(self.robot, physicsClientId=self.client))
        for solid, obj in zip(self.solids, self.objects):
            put(obj, compose(base, solid.local))
        self.manager.update()


class Query:
    """The scene as one arm query sees it: the held body apart, the touched bodies apart,
    and the robot's own base, which what the hand holds must not sink into either."""

    def __init__(self, scene: Scene, held: int | None, touched: frozenset[int], tolerances: Tolerances,
                 body: fcl.DynamicAABBTreeCollisionManager | None = None) -> None:
        self.version, self.held, self.touched_bodies = scene.version, held, touched
        self.tolerances = tolerances
        self.body = body
        others = sorted(set(scene.bodies) - {held} - set(touched))
        self.fixed = _manager(scene.objects(b for b in others if scene.bodies[b].fixed))
        self.loose = _manager(scene.objects(b for b in others if not scene.bodies[b].fixed))
        self.touched = _manager(scene.objects(sorted(touched - {held})))
        self.held_solids = scene.solids(held) if held is not None else []
        self.held_objects = [fcl.CollisionObject(s.geometry, fcl.Transform()) for s in self.held_solids]
        self.carried = _manager(self.held_objects)
        self.held_grown = ([fcl.CollisionObject(s.geometry, fcl.Transform())
                            for s in solids_of(scene.client, held, -1, tolerances.carry_clearance)]
                           if held is not None and tolerances.carry_clearance > 0 else [])
        self.carried_grown = _manager(self.held_grown)

    def arm_colliding(self, arm: ArmSolids) -> bool:
        """Whether the placed arm comes within the margin of fixed things or sinks too deep
        into a loose one, or comes within the margin of a touched body with other than its
        fingers, or presses its fingers too deep into one."""
        return (collide(self.fixed, arm.grown) or collide(self.loose, arm.shrunk)
                or bool(self.touched_bodies) and (collide(self.touched, arm.palm) or collide(self.touched, arm.fingertips)))

    def links_colliding(self, arm: ArmSolids) -> bool:
        """Whether the placed arm's links other than its fingers come within the margin of
        fixed things (the test of a grip point, where the fingers close on what is there)."""
        return collide(self.fixed, arm.palm)

    def held_colliding(self, carried: LinkPose) -> bool:
        """Whether the held body, its inertial frame placed at `carried`, sinks too deep
        into anything."""
        if not self.held_objects:
            return False
        for solid, obj in zip(self.held_solids, self.held_objects):
            put(obj, compose(carried, solid.local))
        self.carried.update()
        tol = self.tolerances
        request = fcl.CollisionRequest(num_max_contacts=16, enable_contact=True)

        def sinking(o1: fcl.CollisionObject, o2: fcl.CollisionObject, data: fcl.CollisionData) -> bool:
            result = fcl.CollisionResult()
            if fcl.collide(o1, o2, request, result):
                # o1 is the scene's, o2 the held body's: FCL's normal points from o1 to o2.
                data.done = any(c.penetration_depth > tol.held_depth and c.normal[2] >= tol.pressed_down
                                for c in result.contacts)
            return data.done

        for manager in (self.fixed, self.loose, self.touched, *([self.body] if self.body is not None else [])):
            data = fcl.CollisionData()
            manager.collide(self.carried, data, sinking)
            if data.done:
                return True
        return False

    def clear_of_loose(self, arm: ArmSolids, carried: LinkPose | None) -> bool:
        """Whether the placed arm keeps `arm_clearance` from every loose thing (other than
        the touched ones) and what it holds, its inertial frame at `carried`, keeps
        `carry_clearance` from them: the stricter test a planned motion is tried with first,
        because a path that grazes a cup or a package in the plan knocks it over when the
        arm lags, when an edge between two checked configurations cuts a corner, or when
        the held thing swings on the way."""
        if collide(self.loose, arm.clear()):
            return False
        if carried is None or not self.held_grown:
            return True
        for obj, solid in zip(self.held_grown, self.held_solids):
            put(obj, compose(carried, solid.local))
        self.carried_grown.update()
        return not collide(self.loose, self.carried_grown)


def clearance(scene: Scene, arm: ArmSolids, margin: float) -> float:
    """The smallest distance, up to CLEARANCE_LIMIT, from the placed arm to the static
    bodies (measured from the grown solids, plus the margin they were grown by)."""
    data = fcl.DistanceData()
    data.result.min_distance = CLEARANCE_LIMIT
    scene.fixed().distance(arm.grown, data, fcl.defaultDistanceCallback)
    return min(CLEARANCE_LIMIT, max(0.0, float(data.result.min_distance)) + margin)
