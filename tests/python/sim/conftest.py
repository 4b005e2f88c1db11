"""Shared fixtures: a few kitchens built once per module, and helpers to run goals."""
from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from sim import FaultProfile, Sim
from sim.world import MODELS

FACING_WORKTOP = math.pi / 2


def run(sim: Sim, goal: str, params: dict, timeout: float = 30.0):
    """Start a goal and step until it ends."""
    handle = sim.robot.start(goal, params)
    sim.run_until_done(handle, timeout)
    return handle


@pytest.fixture(scope="module")
def kitchen():
    sim = Sim(seed=0, faults=FaultProfile.none())
    sim.step(240)
    yield sim
    sim.close()


@pytest.fixture
def world_copy(tmp_path: Path):
    """Write a modified copy of kitchen.json next to the object catalogue; returns a writer."""
    def write(change) -> Path:
        data = json.loads((MODELS / "kitchen.json").read_text())
        change(data)
        (tmp_path / "objects.json").write_text((MODELS / "objects.json").read_text())
        path = tmp_path / "kitchen.json"
        path.write_text(json.dumps(data))
        return path
    return write
