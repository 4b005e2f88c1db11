"""Base goals: turning to an angle and navigating along a planned, collision-free path.

The base is kinematic: each physics step it is moved along the path under velocity and
acceleration limits (PyBullet carries the arms and, through the grasp constraints, what
the hands hold). It never passes through furniture, because the path comes from the
floor-plan planner and every few steps the robot's contacts are checked: a body in the
way triggers one replan around it, and navigation_blocked if there is none.

The controllers drive the robot through `Chassis`, what they need of it (robot.Robot).
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, Protocol

import numpy as np
import pybullet as p

from .contacts import contact_points
from .goals import GoalError
from .navigation import FOOTPRINT, IDLE_REACH, FloorGrid, Reach, angle_diff
from .robot_model import RobotModel
from .values import Pose2D

ACCELERATION = 0.8
ANGULAR_ACCELERATION = 2.0
CHECK_EVERY = 6
ESCAPE_DISTANCE = 0.3   # m a drive may push a loose thing it touched at its start
ESCAPE_DEEPER = 0.003   # m deeper than at its start a drive may press into furniture it touched then
SKIRT_HEIGHT = 0.03     # m: a loose thing on the floor lower than this the base's skirt pushes aside
REACH_MARGIN = 0.04     # m kept beyond an arm held out, from what stands as tall as it
REACH_HEIGHT_MARGIN = 0.05  # m: furniture this much below an arm held out counts as meeting it


def _avoided(value: Any) -> tuple[tuple[float, float, float, float], ...]:
    """The `avoid` parameter: footprints [x, y, half_x, half_y] of loose things (ValueError
    if one is not four numbers)."""
    rects = []
    for rect in value or []:
        if not isinstance(rect, (list, tuple)) or len(rect) != 4:
            raise ValueError(f"'avoid' takes [x, y, half_x, half_y] rectangles, got {rect!r}")
        rects.append(tuple(float(v) for v in rect))
    return tuple(rects)


def _profile(distance: float, limit: float, accel: float) -> float:
    """The largest speed from which the base can still stop within `distance`."""
    return min(limit, math.sqrt(2.0 * accel * max(distance, 0.0)))


class Chassis(Protocol):
    """What a base goal needs of the robot: its body, the bodies it may not touch, the
    kinematic base and the floor plan."""

    model: RobotModel
    client: int
    floor: int
    static_bodies: set[int]
    obstacles: set[int]

    def hands_held(self) -> set[int]: ...

    def base_pose(self) -> Pose2D: ...

    def set_base(self, x: float, y: float, yaw: float, velocity: tuple[float, float, float]) -> None: ...

    def body_name(self, body: int) -> str: ...

    def floor_grid(self, extra: set[int] = ...,
                   avoid: tuple[tuple[float, float, float, float], ...] = ..., min_top: float = ...) -> FloorGrid: ...

    def reach(self) -> Reach: ...


class BaseController:
    """Common state: the robot, the step counter for contact checks, the current speeds."""

    def __init__(self, robot: Chassis) -> None:
        self.robot = robot
        self.steps = 0

    def blocked_by(self, ignore: Mapping[int, float] | None = None) -> tuple[int | None, bool]:
        """A body the robot runs into: (body, hit by an arm rather than the base).

        Anything but the floor, what the hands hold and the bodies in `ignore` counts: an
        arm sweeping into a cup stops the base as surely as one sweeping into a cupboard.
        `ignore` maps a body to the deepest contact (a signed distance) that does not
        count with it: -inf for a loose thing that may be pushed aside. A flat loose
        thing on the floor (a fallen knife, a plate), lower than the base's skirt, does
        not count either: the base pushes it aside as it drives.
        """
        robot = self.robot
        ignore = ignore or {}
        for c in contact_points(robot.client, robot.model.body):
            body, link, depth = c.body_b, c.link_a, c.distance
            if body in (robot.model.body, robot.floor) or body in robot.hands_held() \
                    or depth > -0.004 or depth >= ignore.get(body, math.inf):
                continue
            if link == -1 and self._under_skirt(body):
                continue
            return body, link != -1
        return None, False

    def _under_skirt(self, body: int) -> bool:
        robot = self.robot
        if body in robot.static_bodies or body in robot.obstacles:
            return False
        return p.getAABB(body, physicsClientId=robot.client)[1][2] < SKIRT_HEIGHT

    def touched_now(self) -> dict[int, float]:
        """What the robot touches now, each body with the contact a drive away from it may
        still have: any with a loose thing (not furniture, not an obstacle), which it may
        push aside; with furniture or an obstacle, none deeper than now by ESCAPE_DEEPER."""
        robot = self.robot
        touched: dict[int, float] = {}
        for c in contact_points(robot.client, robot.model.body):
            body = c.body_b
            if body in (robot.model.body, robot.floor):
                continue
            if body not in robot.static_bodies and body not in robot.obstacles:
                touched[body] = -math.inf
            else:
                touched[body] = min(touched.get(body, 0.0), c.distance - ESCAPE_DEEPER)
        return touched


class BaseTurn(BaseController):
    """Turn on the spot to an absolute yaw."""

    def __init__(self, robot: Chassis, params: dict[str, Any]) -> None:
        super().__init__(robot)
        self.target = float(params["angle"])
        self.limit = float(params.get("max_vel", 1.0))
        self.omega = 0.0
        self.swept = 0.0

    def tick(self, dt: float) -> bool:
        robot = self.robot
        x, y, yaw = robot.base_pose()
        error = angle_diff(self.target, yaw)
        if abs(error) < 0.005 and abs(self.omega) < 0.05:
            robot.set_base(x, y, self.target, (0.0, 0.0, 0.0))
            return True
        want = math.copysign(_profile(abs(error), self.limit, ANGULAR_ACCELERATION), error)
        step = ANGULAR_ACCELERATION * dt
        self.omega = min(max(want, self.omega - step), self.omega + step)
        if abs(self.omega * dt) > abs(error):
            self.omega = error / dt
        self.swept += abs(self.omega * dt)
        robot.set_base(x, y, yaw + self.omega * dt, (0.0, 0.0, self.omega))
        self.steps += 1
        if self.steps % CHECK_EVERY == 0:
            body, _ = self.blocked_by()
            if body is not None:
                robot.set_base(x, y, yaw, (0.0, 0.0, 0.0))
                raise GoalError("navigation_blocked", reason="an arm or the base hits something while turning",
                                body=robot.body_name(body))
        return False

    def result(self) -> dict[str, Any]:
        return {"angle": self.swept}


class BaseNavigate(BaseController):
    """Drive through optional waypoints to (x, y), then turn to yaw if given."""

    def __init__(self, robot: Chassis, params: dict[str, Any]) -> None:
        super().__init__(robot)
        self.goal = (float(params["x"]), float(params["y"]))
        self.yaw = float(params["yaw"]) if params.get("yaw") is not None else None
        self.limit = float(params.get("max_vel", 0.5))
        self.end_vel = min(float(params.get("end_vel", 0.0)), self.limit)
        self.waypoints = [tuple(map(float, w[:2])) for w in params.get("waypoints", []) or []]
        self.avoid = _avoided(params.get("avoid"))
        self.speed = 0.0
        self.omega = 0.0
        self.travelled = 0.0
        self.replanned = False
        self.finished = False
        # What the robot already touches does not stop it driving away: for its first
        # ESCAPE_DISTANCE it may push aside a loose thing it touches (a cup fallen
        # against it), and leave furniture an arm or the base was stopped against, as
        # long as it does not press deeper into it (touched_now).
        self.touched_at_start = self.touched_now()
        self.path = self._plan(set())

    def _plan(self, extra: set[int]) -> list[tuple[float, float]]:
        robot = self.robot
        x, y, _ = robot.base_pose()
        # a believed thing that the start or the goal stands on cannot be driven around
        avoid = tuple(r for r in self.avoid
                      if not any(abs(px - r[0]) < r[2] + FOOTPRINT and abs(py - r[1]) < r[3] + FOOTPRINT
                                 for px, py in ((x, y), self.goal)))
        grid = robot.floor_grid(extra, avoid)
        if not grid.free(*self.goal):
            raise GoalError("location_unreachable", reason="the goal pose is inside furniture or an obstacle",
                            x=self.goal[0], y=self.goal[1], clearance=round(grid.clearance_at(*self.goal), 3))
        # an arm held out beyond the idle arms sweeps a wider circle at its height: keep
        # that reach from what stands that tall where a path does (navigation.py); not
        # where a hand or what it carries is over furniture still (a fork just taken out
        # of a drawer), which a drive away from it would drag along, nor where a hand
        # pulls a drawer, whose path the drive is
        reach = robot.reach()
        tall = (robot.floor_grid(extra, min_top=round(reach.low - REACH_HEIGHT_MARGIN, 2))
                if reach.radius > IDLE_REACH and not reach.pulling else None)
        if tall is not None and np.any(grid.exact(np.array(reach.hands)) <= 0.0):
            tall = None
        # the whole reach kept, else half of what it reaches out beyond the idle arms, else
        # as much of it as the floor allows (a goal in a passage narrower than the reach)
        kept = ((reach.radius + REACH_MARGIN, (reach.radius + REACH_MARGIN + IDLE_REACH) / 2)
                if tall is not None else ())
        path: list[tuple[float, float]] = [(x, y)]
        for target in [*self.waypoints, self.goal]:
            leg = next((leg for radius in kept if (leg := grid.plan(path[-1], target, tall, radius))), None) \
                or (grid.plan(path[-1], target, tall, kept[0], soft=True) if kept else grid.plan(path[-1], target))
            if leg is None:
                raise GoalError("navigation_blocked", reason="no collision-free path", x=target[0], y=target[1])
            path += leg[1:]
        return path

    def _remaining(self, x: float, y: float) -> float:
        points = [(x, y), *self.path[1:]]
        return sum(math.dist(a, b) for a, b in zip(points, points[1:]))

    def tick(self, dt: float) -> bool:
        robot = self.robot
        x, y, yaw = robot.base_pose()
        while len(self.path) > 1 and math.dist((x, y), self.path[1]) < 1e-4:
            self.path.pop(0)
        remaining = self._remaining(x, y)
        want = _profile(remaining, self.limit, ACCELERATION)
        self.speed = min(self.speed + ACCELERATION * dt, want)
        step = min(self.speed * dt, remaining)
        nx, ny = x, y
        heading = (0.0, 0.0)
        while step > 1e-9 and len(self.path) > 1:
            tx, ty = float(self.path[1][0]), float(self.path[1][1])
            dx, dy = tx - nx, ty - ny
            dist = math.hypot(dx, dy)
            heading = (dx / max(dist, 1e-9), dy / max(dist, 1e-9))
            if dist <= step:
                nx, ny = tx, ty
                step -= dist
                self.path.pop(0)
            else:
                nx, ny = nx + heading[0] * step, ny + heading[1] * step
                step = 0.0
        nyaw = yaw
        if self.yaw is not None:
            error = angle_diff(self.yaw, yaw)
            w_want = math.copysign(_profile(abs(error), 1.0, ANGULAR_ACCELERATION), error)
            w_step = ANGULAR_ACCELERATION * dt
            self.omega = min(max(w_want, self.omega - w_step), self.omega + w_step)
            if abs(self.omega * dt) > abs(error):
                self.omega = error / dt
            nyaw = yaw + self.omega * dt
        self.travelled += math.dist((x, y), (nx, ny))
        velocity = (heading[0] * self.speed, heading[1] * self.speed, self.omega)
        robot.set_base(nx, ny, nyaw, velocity)
        self.steps += 1
        if self.steps % CHECK_EVERY == 0:
            self._check_contacts(x, y, yaw)
        remaining = self._remaining(nx, ny)
        yaw_done = self.yaw is None or abs(angle_diff(self.yaw, nyaw)) < 0.01
        if remaining < 1e-4 and yaw_done:    # at the goal itself, whichever way the path came
            robot.set_base(*self.goal, self.yaw if self.yaw is not None else nyaw, (0.0, 0.0, 0.0))
            return True
        if not self.finished and yaw_done and self.end_vel > 0 and self.speed <= self.end_vel + 1e-6 \
                and remaining <= self.end_vel ** 2 / (2 * ACCELERATION) + 1e-3:
            self.finished = True
        return False

    def _check_contacts(self, x: float, y: float, yaw: float) -> None:
        body, arm_contact = self.blocked_by(self.touched_at_start if self.travelled < ESCAPE_DISTANCE else None)
        if body is None:
            return
        robot = self.robot
        robot.set_base(x, y, yaw, (0.0, 0.0, 0.0))
        self.speed = 0.0
        if arm_contact or self.replanned:
            raise GoalError("navigation_blocked", reason="the robot runs into something",
                            body=robot.body_name(body))
        self.replanned = True
        self.path = self._plan({body})

    def result(self) -> dict[str, Any]:
        return {"distance": self.travelled}
