"""A drive that starts against furniture (a base or an arm stopped against it) may leave
it, but not press deeper into it."""
from __future__ import annotations

import math

import pytest

from conftest import run
from sim import FaultProfile, GoalStatus, Sim
from sim.base import ESCAPE_DEEPER, BaseNavigate
from sim.contacts import contact_points

# The cupboard stands at x 4.0-4.6 with its front face at y 3.53, facing -y; the base's
# radius is 0.26 m: at y 3.278 it presses 8 mm into the front.
PRESSED = (4.3, 3.278, -math.pi / 2)


@pytest.fixture()
def pressed():
    sim = Sim(seed=0, faults=FaultProfile.none())
    sim.robot.set_base(*PRESSED, (0.0, 0.0, 0.0))
    sim.step(1)
    yield sim
    sim.close()


def _cupboard(sim: Sim) -> int:
    return sim.kitchen.bodies["cupboard"]


def _depth(sim: Sim, body: int) -> float:
    return min(c.distance for c in contact_points(sim.client, sim.robot.model.body, body_b=body))


def test_a_drive_that_starts_against_furniture_drives_away(pressed):
    assert _depth(pressed, _cupboard(pressed)) < -0.004
    h = run(pressed, "base_navigate", {"x": 4.3, "y": 2.8, "yaw": -math.pi / 2})
    assert h.status is GoalStatus.SUCCEEDED, h.failure
    assert math.dist(pressed.robot.state().base[:2], (4.3, 2.8)) < 0.01


def test_furniture_touched_at_the_start_counts_only_deeper_than_then(pressed):
    drive = BaseNavigate(pressed.robot, {"x": 4.3, "y": 2.8})
    cupboard = _cupboard(pressed)
    now = _depth(pressed, cupboard)
    assert drive.touched_at_start[cupboard] == pytest.approx(now - ESCAPE_DEEPER)
    assert drive.blocked_by(drive.touched_at_start) == (None, False)
    assert drive.blocked_by({cupboard: now + 0.001})[0] == cupboard
    assert drive.blocked_by()[0] == cupboard
