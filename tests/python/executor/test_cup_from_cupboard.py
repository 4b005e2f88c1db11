"""The acceptance path of the plan executive: a cup that starts inside the closed
cupboard ends on the table, the cupboard closed again and the arms idle."""
from __future__ import annotations

import pybullet as p
import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.trace import Trace
from sim import FaultProfile, Sim

GOAL = "entity_placed_at_location(some(entity,[type(cup)]),some(location,[on(table)]))"


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def cups_on_table(sim: Sim) -> list[str]:
    on_table = []
    for name, obj in sim.objects.items():
        if obj.type.name != "cup":
            continue
        (x, y, z), _ = p.getBasePositionAndOrientation(obj.body, physicsClientId=sim.client)
        if 1.8 <= x <= 3.2 and 0.75 <= y <= 1.65 and abs(z - 0.74) < 0.02:
            on_table.append(name)
    return on_table


@pytest.mark.parametrize("seed", [3])
def test_cup_from_the_closed_cupboard_to_the_table(kb, seed):
    sim = Sim(seed=seed, faults=FaultProfile.none())
    try:
        assert cups_on_table(sim) == []
        result = Executive(sim, kb, Trace()).run(GOAL, seed, time_limit=300)
        sim.step(120)
        assert result.success, result.failure
        assert len(cups_on_table(sim)) == 1
        assert abs(sim.part_position("cupboard_door")) < 0.1
        state = sim.robot.state()
        assert state.idle == {"left": True, "right": True}
    finally:
        sim.close()
