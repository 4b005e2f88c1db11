"""RRT-Connect on small joint spaces: paths stay valid, a start in contact is left."""
from __future__ import annotations

import numpy as np

from sim.planner import ESCAPE, rrt_connect


def _wall(q: np.ndarray) -> bool:
    """Valid unless in the wall 0.4 <= q0 <= 0.6 with q1 below 0.8."""
    return not (0.4 <= q[0] <= 0.6 and q[1] < 0.8)


def test_a_path_round_a_wall_is_valid_everywhere():
    rng = np.random.default_rng(0)
    path = rrt_connect([0.0, 0.0], [1.0, 0.0], [-1.0, -1.0], [2.0, 2.0], _wall, rng)
    assert path is not None and np.allclose(path[0], [0.0, 0.0]) and np.allclose(path[-1], [1.0, 0.0])
    for a, b in zip(path, path[1:]):
        for t in np.linspace(0.0, 1.0, 50):
            assert _wall(a + (b - a) * t)


def test_a_start_in_contact_is_left_but_not_crossed():
    def in_contact_at_start(q: np.ndarray) -> bool:      # the start itself touches something
        return _wall(q) and float(np.max(np.abs(q))) > 0.05

    rng = np.random.default_rng(0)
    path = rrt_connect([0.0, 0.0], [1.0, 0.0], [-1.0, -1.0], [2.0, 2.0], in_contact_at_start, rng)
    assert path is not None
    for a, b in zip(path, path[1:]):
        for t in np.linspace(0.0, 1.0, 50):
            q = a + (b - a) * t
            assert in_contact_at_start(q) or float(np.max(np.abs(q))) <= ESCAPE
