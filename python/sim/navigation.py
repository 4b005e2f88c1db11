"""Base path planning: grid A* over the round footprint, against furniture as it is now.

The floor plan is rasterised from the boxes of the static bodies at their current pose
(so an open door or a pulled-out drawer blocks the floor it covers) and from obstacle
bodies. A cell is blocked when the footprint (base radius plus arm overhang) centred on it
would overlap a box; cells near boxes cost more, so that paths keep some clearance.

An arm held out beyond the footprint (carrying a cup out in front, the elbow out to the
side) sweeps a wider circle at its height: the drive then also keeps that reach from the
boxes tall enough to meet the arm (`FloorGrid.plan` with a `Reach`), except near its
start and its goal, where it may stand as close to them as it stands there and move away
(or towards the goal) at REACH_SLOPE metres of clearance per metre driven. Where no path
keeps that reach, the drive (`BaseNavigate`) keeps half of what the arm reaches beyond the
idle arms, and where none keeps that either (a goal in a passage narrower than the reach,
such as a seat between the table and the wall), the footprint only, with each cell short
of the reach costing the more the shorter it falls (SHORTFALL_COST): the drive comes as
close to the tall boxes as the floor makes it, no closer.
"""
from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np
import pybullet as p

from .bodies import BoxRecord

RESOLUTION = 0.05
FOOTPRINT = 0.32  # base radius 0.26 and a 6 cm margin; lets the base pass the 0.7 m gap south of the table
CLEARANCE = 0.42
ARM_OVERHANG = 0.06  # the idle arms' fingers reach 0.37 m from the centre, ahead of the shoulders
IDLE_REACH = 0.40  # m from the centre: arms reaching no further than this are planned for as idle
REACH_SLOPE = 0.5  # m of reach clearance to gain per metre driven away from the start (or goal)
SHORTFALL_COST = 20.0  # per m short of the reach: the step cost factor of a cell, as 1 + this * shortfall


Frame = tuple[tuple[float, float, float], tuple[float, float, float, float]]
# floor points (..., 2), and their clearances where known -> whether each keeps the reach
Kept = Callable[..., np.ndarray]
MOVES = [(dx, dy, math.hypot(dx, dy)) for dx in (-1, 0, 1) for dy in (-1, 0, 1) if dx or dy]


def box_frames(client: int, boxes: Iterable[BoxRecord]) -> dict[tuple[int, int], Frame]:
    """The world frame of each (body, link) the boxes are given in, now."""
    frames: dict[tuple[int, int], Frame] = {}
    for rec in boxes:
        key = (rec.body, rec.link)
        if key not in frames:
            if rec.link < 0:
                frames[key] = p.getBasePositionAndOrientation(rec.body, physicsClientId=client)
            else:
                state = p.getLinkState(rec.body, rec.link, computeForwardKinematics=True, physicsClientId=client)
                frames[key] = (state[4], state[5])
    return frames


@dataclass(frozen=True)
class Reach:
    """How far out the robot's arms (and what they hold) reach from the base's centre
    (m), the height of their lowest point that far out (m), where on the floor the hands
    and what they carry are (x, y), and whether a hand holds a door or a drawer."""

    radius: float
    low: float
    hands: tuple[tuple[float, float], ...] = ()
    pulling: bool = False   # a hand holds a door or drawer by its handle


def box_rectangles(client: int, boxes: Iterable[BoxRecord], frames: dict[tuple[int, int], Frame],
                   max_z: float = 1.6, swinging: frozenset[tuple[int, int]] = frozenset(),
                   min_top: float = 0.02) -> list[tuple[np.ndarray, np.ndarray]]:
    """Floor projections of boxes whose top is above `min_top`, their links at `frames`
    (`box_frames`), as (centre, axes*half) pairs: 2-vector, 2x2 matrix.

    The boxes of `swinging` links (body, link), the doors, grow by ARM_OVERHANG on every
    side: an open door stands free at arm height, where the round footprint does not
    cover the idle arms' fingers."""
    out = []
    for rec in boxes:
        key = (rec.body, rec.link)
        frame_pos, frame_orn = frames[key]
        local_orn = p.getQuaternionFromEuler([0, 0, rec.yaw])
        pos, orn = p.multiplyTransforms(frame_pos, frame_orn, rec.position, local_orn, physicsClientId=client)
        rot = np.array(p.getMatrixFromQuaternion(orn, physicsClientId=client)).reshape(3, 3)
        half = np.array(rec.half)
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
        world = corners @ rot.T + np.array(pos)
        if world[:, 2].min() > max_z or world[:, 2].max() < min_top:
            continue
        axis = rot[:2, 0]
        norm = float(np.linalg.norm(axis))
        axis = axis / norm if norm > 1e-6 else np.array([1.0, 0.0])
        perp = np.array([-axis[1], axis[0]])
        flat = world[:, :2]
        u, v = flat @ axis, flat @ perp
        centre = axis * (u.max() + u.min()) / 2 + perp * (v.max() + v.min()) / 2
        grow = ARM_OVERHANG if key in swinging else 0.0
        axes = np.stack([axis * ((u.max() - u.min()) / 2 + grow), perp * ((v.max() - v.min()) / 2 + grow)])
        out.append((centre, axes))
    return out


class FloorRectangles:
    """`box_rectangles` of one client, worked out again only where a box's frame has
    moved since the last call (a door opened, an obstacle fell): the projection costs
    milliseconds, the frames microseconds."""

    def __init__(self, client: int) -> None:
        self.client = client
        # the last answer for each lowest top asked for (the floor's, an arm's height)
        self._last: dict[float, tuple[tuple, list[tuple[np.ndarray, np.ndarray]]]] = {}

    def __call__(self, boxes: Iterable[BoxRecord], swinging: frozenset[tuple[int, int]] = frozenset(),
                 min_top: float = 0.02) -> list[tuple[np.ndarray, np.ndarray]]:
        boxes = tuple(boxes)
        frames = box_frames(self.client, boxes)
        key = (boxes, swinging, tuple(frames.items()))
        last = self._last.get(min_top)
        if last is None or last[0] != key:
            if len(self._last) > 4:
                self._last.clear()
            last = self._last[min_top] = (key, box_rectangles(self.client, boxes, frames, swinging=swinging,
                                                              min_top=min_top))
        return list(last[1])


class FloorGrid:
    """Clearance of each floor cell to the nearest box, and A* over the free cells."""

    def __init__(self, size: tuple[float, float], rectangles: list[tuple[np.ndarray, np.ndarray]]) -> None:
        self.nx = int(math.ceil(size[0] / RESOLUTION))
        self.ny = int(math.ceil(size[1] / RESOLUTION))
        xs = (np.arange(self.nx) + 0.5) * RESOLUTION
        ys = (np.arange(self.ny) + 0.5) * RESOLUTION
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        self.size = size
        self.rectangles = rectangles
        # The boxes stacked once, so that a clearance question is one array expression.
        if rectangles:
            axes = np.array([a for _, a in rectangles], float)            # (R, 2, 2)
            self._centres = np.array([c for c, _ in rectangles], float)   # (R, 2)
            self._half = np.linalg.norm(axes, axis=2)                     # (R, 2)
            self._units = axes / np.maximum(self._half[..., None], 1e-9)  # (R, 2, 2)
            extent = np.abs(axes[:, 0]) + np.abs(axes[:, 1])               # (R, 2): the boxes' bounds
            self._low, self._high = self._centres - extent, self._centres + extent
        self.clearance = self.exact(np.stack([gx, gy], axis=-1))
        self._lists: tuple[list[float], list[float]] | None = None   # _search_lists

    def exact(self, points: np.ndarray, boxes: np.ndarray | None = None) -> np.ndarray:
        """Distance from points (..., 2) to the nearest box or room wall (negative inside a
        box); of the boxes only those `boxes` (a mask) selects, where given."""
        points = np.asarray(points, float)
        gx, gy = points[..., 0], points[..., 1]
        clearance = np.minimum(np.minimum(gx, self.size[0] - gx), np.minimum(gy, self.size[1] - gy))
        if not self.rectangles or boxes is not None and not boxes.any():
            return clearance
        centres, units, half = ((self._centres, self._units, self._half) if boxes is None
                                else (self._centres[boxes], self._units[boxes], self._half[boxes]))
        rel = points[..., None, :] - centres                               # (..., R, 2)
        u = np.abs(np.sum(rel * units[:, 0], axis=-1)) - half[:, 0]
        v = np.abs(np.sum(rel * units[:, 1], axis=-1)) - half[:, 1]
        outside = np.hypot(np.maximum(u, 0), np.maximum(v, 0))
        inside = np.minimum(np.maximum(u, v), 0)
        return np.minimum(clearance, np.min(outside + inside, axis=-1))

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """The cell that contains a floor point (clamped to the grid)."""
        return (min(max(int(x / RESOLUTION), 0), self.nx - 1), min(max(int(y / RESOLUTION), 0), self.ny - 1))

    def clearance_at(self, x: float, y: float) -> float:
        """Distance from a floor point to the nearest box."""
        return float(self.exact(np.array([x, y], float)))

    def free(self, x: float, y: float) -> bool:
        """True if the footprint centred on the point touches no box."""
        return self.clearance_at(x, y) >= FOOTPRINT

    def _line_free(self, a: tuple[float, float], b: tuple[float, float], kept: Kept | None = None) -> bool:
        steps = max(2, int(math.dist(a, b) / (RESOLUTION / 2)))
        t = np.linspace(0.0, 1.0, steps + 1)[:, None]
        points = np.asarray(a, float) + (np.asarray(b, float) - np.asarray(a, float)) * t
        # only the boxes whose bounds come within the footprint of the segment's can be that near
        near = None
        if self.rectangles:
            low, high = np.minimum(a, b) - FOOTPRINT - 1e-6, np.maximum(a, b) + FOOTPRINT + 1e-6
            near = np.all((self._high >= low) & (self._low <= high), axis=1)
        if not np.all(self.exact(points, near) >= FOOTPRINT):
            return False
        return kept is None or bool(np.all(kept(points[1:-1])))

    def _search_lists(self) -> tuple[list[float], list[float]]:
        """The cells' clearances and the cost factor of a step into each (paths keep some
        clearance: cells nearer than CLEARANCE to a box cost up to four times more), flat."""
        if self._lists is None:
            clear = self.clearance.ravel().tolist()
            self._lists = (clear, [1.0 + 3.0 * max(0.0, CLEARANCE - c) / CLEARANCE for c in clear])
        return self._lists

    def _centres_grid(self) -> np.ndarray:
        """The cells' centres, (nx, ny, 2)."""
        xs = (np.arange(self.nx) + 0.5) * RESOLUTION
        ys = (np.arange(self.ny) + 0.5) * RESOLUTION
        return np.stack(np.meshgrid(xs, ys, indexing="ij"), axis=-1)

    def plan(self, start: tuple[float, float], goal: tuple[float, float], tall: FloorGrid | None = None,
             reach: float = 0.0, soft: bool = False) -> list[tuple[float, float]] | None:
        """A shortcut A* path from start to goal (both included), or None if there is none.

        The start cell may lie inside the footprint margin (the robot stands close to
        furniture after a reach, or a door it opened swung towards it); the search leaves
        it through cells of growing clearance for free cells. With `tall` (the grid of
        the boxes an arm held out meets) the path also keeps `reach` from those boxes,
        relaxed near the start and the goal (`_reach_need`); `soft`, it may pass cells
        short of it, at a cost that grows with the shortfall (SHORTFALL_COST).
        """
        if not self.free(*goal):
            return None
        s, g = self.cell(*start), self.cell(*goal)
        ny = self.ny
        # cells as flat indices i * ny + j (their order is that of (i, j)), the clearances
        # and step costs as lists: the search reads them cell by cell
        clear_at, penalty_at = self._search_lists()
        kept_at, need = None, None
        if tall is not None:
            need = _reach_need(tall, reach, start, goal)
            short = np.maximum(need(self._centres_grid()) - tall.clearance, 0.0)
            if soft:
                penalty_at = (np.asarray(penalty_at) * (1.0 + SHORTFALL_COST * short.ravel())).tolist()
            else:
                kept_at = (short <= 1e-9).ravel().tolist()
        start_index, goal_index = s[0] * ny + s[1], g[0] * ny + g[1]
        frontier = [(0.0, 0.0, start_index)]
        came: dict[int, int | None] = {start_index: None}
        cost = {start_index: 0.0}
        while frontier:
            _, c, cur = heapq.heappop(frontier)
            if cur == goal_index:
                break
            if c > cost[cur]:
                continue
            ci, cj = divmod(cur, ny)
            here = clear_at[cur]
            for dx, dy, step in MOVES:
                ni, nj = ci + dx, cj + dy
                if not (0 <= ni < self.nx and 0 <= nj < ny):
                    continue
                nxt = ni * ny + nj
                clear = clear_at[nxt]
                if clear < FOOTPRINT and clear < here and nxt != goal_index:
                    continue
                if kept_at is not None and not kept_at[nxt] and nxt != goal_index:
                    continue
                new = c + step * RESOLUTION * penalty_at[nxt]
                if new < cost.get(nxt, math.inf):
                    cost[nxt] = new
                    came[nxt] = cur
                    h = math.dist((ni, nj), g) * RESOLUTION
                    heapq.heappush(frontier, (new + h, new, nxt))
        if goal_index not in came:
            return None
        cells = []
        at: int | None = goal_index
        while at is not None:
            i, j = divmod(at, ny)
            cells.append(((i + 0.5) * RESOLUTION, (j + 0.5) * RESOLUTION))
            at = came[at]
        cells.reverse()
        cells[0], cells[-1] = start, goal
        path = [cells[0]]
        k = 0
        while k < len(cells) - 1:
            far = len(cells) - 1
            while far > k + 1 and not self._line_free(cells[k], cells[far], _segment_kept(tall, need, soft,
                                                                                         cells[k], cells[far])):
                far -= 1
            path.append(cells[far])
            k = far
        return path


def _reach_need(tall: FloorGrid, reach: float, start: tuple[float, float],
                goal: tuple[float, float]) -> Callable[[np.ndarray], np.ndarray]:
    """The reach points (..., 2) are to keep from the tall boxes: `reach`, or as close as
    the start (the goal) stands to them plus REACH_SLOPE times the distance from it,
    whichever is less."""
    at_start, at_goal = tall.clearance_at(*start), tall.clearance_at(*goal)
    start_xy, goal_xy = np.asarray(start, float), np.asarray(goal, float)

    def need(points: np.ndarray) -> np.ndarray:
        near_start = at_start + REACH_SLOPE * np.linalg.norm(points - start_xy, axis=-1)
        near_goal = at_goal + REACH_SLOPE * np.linalg.norm(points - goal_xy, axis=-1)
        return np.minimum(reach, np.minimum(near_start, near_goal))
    return need


def _segment_kept(tall: FloorGrid | None, need: Callable[[np.ndarray], np.ndarray] | None, soft: bool,
                  a: tuple[float, float], b: tuple[float, float]) -> Kept | None:
    """What a shortcut from a to b keeps: the reach needed (`need`) from the tall boxes;
    `soft`, no less of it than its ends keep."""
    if tall is None or need is None:
        return None
    if not soft:
        return lambda points: tall.exact(points) >= need(points) - 1e-9
    ends = np.array([a, b], float)
    bound = float(np.max(need(ends) - tall.exact(ends)))
    return lambda points: need(points) - tall.exact(points) <= bound + 1e-9


def angle_diff(a: float, b: float) -> float:
    """a - b wrapped into [-pi, pi)."""
    return (a - b + math.pi) % (2 * math.pi) - math.pi
