"""A blocked arm names what its links and fingers touch (failure parameter `by`)."""
from __future__ import annotations

import pytest

from sim import FaultProfile, Sim
from sim.controllers import arm_blockers


@pytest.fixture()
def sim():
    sim = Sim(seed=0, faults=FaultProfile.none())
    yield sim
    sim.close()


def test_a_thing_against_one_arm_s_finger_is_named_for_that_arm_only(sim):
    model = sim.robot.model
    assert arm_blockers(sim.robot, "left") == [] and arm_blockers(sim.robot, "right") == []
    x, y, z = model.link_pose(model.arms["left"].fingers[0]).position
    sim.add_object("cup_in_the_way", "cup", (x + 0.03, y + 0.02, z - 0.05))
    sim.step(1)
    assert arm_blockers(sim.robot, "left") == ["cup_in_the_way"]
    assert arm_blockers(sim.robot, "right") == []
