"""RRT-Connect in an arm's joint space, seeded from the simulator's Generator.

Two trees grow towards random samples and towards each other; edges are checked at a
fixed joint-space resolution; the found path is shortcut. See python/sim/README.md for
why this is used instead of OMPL.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache

import numpy as np

Config = np.ndarray
ESCAPE = 0.2


@lru_cache(maxsize=256)
def _coarse_to_fine(steps: int) -> tuple[int, ...]:
    """1..steps, the last first and then by halving the gaps, so that an edge into an
    obstacle meets it after a few checks rather than after half of them on average."""
    order, gaps = [steps] if steps else [], [(0, steps)]
    while gaps:
        lo, hi = gaps.pop(0)
        if hi - lo > 1:
            mid = (lo + hi) // 2
            order.append(mid)
            gaps += [(lo, mid), (mid, hi)]
    return tuple(order)


def _edge_free(a: Config, b: Config, valid: Callable[[Config], bool], resolution: float) -> bool:
    steps = int(np.ceil(np.max(np.abs(b - a)) / resolution))
    return all(valid(a + (b - a) * (k / steps)) for k in _coarse_to_fine(steps))


class _Tree:
    def __init__(self, root: Config) -> None:
        self.nodes = [root]
        self.parents = [-1]
        # the nodes as rows of one array (grown by doubling), for the nearest-node search
        self._rows = np.empty((16, len(root)))
        self._rows[0] = root

    def nearest(self, q: Config) -> int:
        return int(np.argmin(np.sum((self._rows[:len(self.nodes)] - q) ** 2, axis=1)))

    def add(self, q: Config, parent: int) -> int:
        if len(self.nodes) == len(self._rows):
            self._rows = np.concatenate([self._rows, np.empty_like(self._rows)])
        self._rows[len(self.nodes)] = q
        self.nodes.append(q)
        self.parents.append(parent)
        return len(self.nodes) - 1

    def path_to(self, index: int) -> list[Config]:
        out = []
        while index >= 0:
            out.append(self.nodes[index])
            index = self.parents[index]
        return out[::-1]


def _extend(tree: _Tree, target: Config, valid: Callable[[Config], bool], step: float,
            resolution: float) -> tuple[str, int]:
    near = tree.nearest(target)
    q = tree.nodes[near]
    delta = target - q
    dist = float(np.max(np.abs(delta)))
    new = target if dist <= step else q + delta * (step / dist)
    if not _edge_free(q, new, valid, resolution):
        return "trapped", near
    index = tree.add(new, near)
    return ("reached" if dist <= step else "advanced"), index


def rrt_connect(start: Sequence[float], goal: Sequence[float], lower: Sequence[float], upper: Sequence[float],
                valid: Callable[[Config], bool], rng: np.random.Generator, max_iterations: int = 1500,
                step: float = 0.3, resolution: float = 0.025) -> list[Config] | None:
    """A collision-free joint path from start to goal, or None within max_iterations.

    A start already in contact (an arm stopped against furniture after a failure) may be
    left through configurations in contact, up to ESCAPE rad (any joint) from it."""
    qs, qg = np.asarray(start, float), np.asarray(goal, float)
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    if not valid(qg):
        return None
    if not valid(qs):
        strict = valid

        def valid(q: Config) -> bool:
            return float(np.max(np.abs(q - qs))) <= ESCAPE or strict(q)
    if _edge_free(qs, qg, valid, resolution):
        return [qs, qg]
    a, b = _Tree(qs), _Tree(qg)
    for _ in range(max_iterations):
        sample = rng.uniform(lo, hi)
        status, index = _extend(a, sample, valid, step, resolution)
        if status != "trapped":
            target = a.nodes[index]
            while True:
                status_b, index_b = _extend(b, target, valid, step, resolution)
                if status_b != "advanced":
                    break
            if status_b == "reached":
                path_a, path_b = a.path_to(index), b.path_to(index_b)
                path = path_a + path_b[::-1][1:]
                if not np.allclose(path[0], qs):
                    path = path[::-1]
                return shortcut(path, valid, resolution, rng)
        a, b = b, a
    return None


def shortcut(path: list[Config], valid: Callable[[Config], bool], resolution: float,
             rng: np.random.Generator, tries: int = 30) -> list[Config]:
    """Drop waypoints whose neighbours see each other."""
    path = list(path)
    for _ in range(tries):
        if len(path) <= 2:
            break
        i, j = sorted(rng.choice(len(path), size=2, replace=False))
        if j - i > 1 and _edge_free(path[i], path[j], valid, resolution):
            path = path[:i + 1] + path[j:]
    return path
