"""Contact points, read from PyBullet and wrapped as ContactPoint values: the one place
that knows the positions of the fields in PyBullet's contact tuples."""
from __future__ import annotations

import pybullet as p

from .values import ContactPoint


def contact_points(client: int, body_a: int, link_a: int | None = None,
                   body_b: int | None = None) -> list[ContactPoint]:
    """The contact points of body A (or its link A) with anything, or with body B, after
    the last physics step."""
    query: dict[str, int] = {"bodyA": body_a, "physicsClientId": client}
    if link_a is not None:
        query["linkIndexA"] = link_a
    if body_b is not None:
        query["bodyB"] = body_b
    return [ContactPoint(link_a=c[3], body_b=c[2], link_b=c[4], distance=c[8], normal_force=c[9])
            for c in p.getContactPoints(**query)]
