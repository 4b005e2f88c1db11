"""Where the simulator has put a thing, for checking a run's result (never for a plan)."""
from __future__ import annotations

import pybullet as p


def pose(sim, name):
    """Ground truth of an object's pose: x, y, z, roll, pitch."""
    (x, y, z), orientation = p.getBasePositionAndOrientation(sim.object_named(name).body, physicsClientId=sim.client)
    roll, pitch, _ = p.getEulerFromQuaternion(orientation)
    return x, y, z, roll, pitch
