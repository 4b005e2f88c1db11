"""Manipulation plans of the library, run by the executive in the real simulator."""
from __future__ import annotations

import pybullet as p
import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.statistics import execution_statistics
from executor.trace import Trace
from ground_truth import pose
from sim import FaultProfile, Sim


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


@pytest.fixture()
def sim():
    world = Sim(seed=1, faults=FaultProfile.none())
    yield world
    world.close()


def test_switching_the_hot_plate_on_and_off(kb, sim):
    trace = Trace()
    executive = Executive(sim, kb, trace)
    on = executive.run("device_switched(hot_plate, on)", 1, time_limit=60)
    assert on.success and sim.processes.is_on("hot_plate")
    assert on.statistics["navigation"]["count"] == 1
    off = executive.run("device_switched(hot_plate, off)", 1, time_limit=sim.time + 60)
    assert off.success and not sim.processes.is_on("hot_plate")
    assert off.statistics["navigation"]["count"] == 0
    stats = execution_statistics(trace.events, kb.basic_goals)
    assert stats["navigation"].count >= 1 and stats["navigation"].total > 0.5
    assert stats["right arm"].count >= 4 and stats["right arm"].total > 0.3


def test_a_device_already_on_is_not_switched_again(kb, sim):
    executive = Executive(sim, kb, Trace())
    assert executive.run("device_switched(tap, on)", 1, time_limit=60).success
    trace = Trace()
    again = Executive(sim, kb, trace).run("device_switched(tap, on)", 1, time_limit=sim.time + 30)
    assert again.success and sim.processes.is_on("tap")
    assert [e.data["reason"] for e in trace.of_kind("skip")][:1] == ["goal holds"]


def test_the_pot_is_carried_with_both_hands_onto_the_hot_plate(kb, sim):
    goal = "entity_placed_at_location(some(entity,[type(cooking_pot)]),some(location,[on(hot_plate)]))"
    result = Executive(sim, kb, Trace()).run(goal, 1, time_limit=200)
    assert result.success, result.failure
    sim.step(120)
    x, y, z, roll, pitch = pose(sim, "cooking_pot")
    assert abs(x - 2.7) < 0.08 and abs(y - 3.68) < 0.08 and abs(z - 0.92) < 0.02
    assert abs(roll) < 0.05 and abs(pitch) < 0.05
    assert sim.robot.state().idle == {"left": True, "right": True}


def test_the_pot_is_filled_with_tap_water(kb, sim):
    goal = "container_filled(some(entity,[type(cooking_pot)]))"
    result = Executive(sim, kb, Trace()).run(goal, 1, time_limit=300)
    assert result.success, result.failure
    pot = sim.object_named("cooking_pot")
    assert pot.fill_level >= 0.6 and "water" in pot.content
    assert not sim.processes.is_on("tap")


def test_the_colander_is_gripped_at_its_rim_and_put_into_the_sink(kb, sim):
    goal = "entity_placed_at_location(some(entity,[type(colander)]),some(location,[in(sink)]))"
    result = Executive(sim, kb, Trace()).run(goal, 1, time_limit=200)
    assert result.success, result.failure
    sim.step(120)
    x, y, z, roll, pitch = pose(sim, "colander")
    # the sink's basin: [1.2, 1.6] x [3.43, 3.93], its floor at 0.75
    assert 1.2 < x < 1.6 and 3.43 < y < 3.93 and abs(z - 0.75) < 0.02
    assert abs(roll) < 0.1 and abs(pitch) < 0.1
    assert sim.robot.state().idle == {"left": True, "right": True}


def test_the_pasta_is_poured_from_its_package_into_the_pot(kb, sim):
    goal = "content_transfilled(some(entity,[type(pasta_package)]),some(entity,[type(cooking_pot)]))"
    result = Executive(sim, kb, Trace()).run(goal, 1, time_limit=200)
    assert result.success, result.failure
    pot = sim.object_named("cooking_pot")
    assert pot.content.get("pasta", 0.0) == pytest.approx(0.5, abs=0.01)
    # the kitchen keeps a spare package: one of the two is poured out, the other is full
    emptied = [name for name in ("pasta_package", "pasta_package_2")
               if sum(sim.object_named(name).content.values()) < 0.01]
    assert len(emptied) == 1 and sim.processes.spilled < 0.01
    _, _, _, roll, pitch = pose(sim, emptied[0])
    assert abs(roll) < 0.2 and abs(pitch) < 0.2   # set upright again in the hand


def test_the_pot_held_in_both_hands_is_drained_into_the_colander_in_the_sink(kb, sim):
    colander, pot = sim.object_named("colander"), sim.object_named("cooking_pot")
    p.resetBasePositionAndOrientation(colander.body, [1.4, 3.68, 0.76], [0, 0, 0, 1], physicsClientId=sim.client)
    pot.content.update({"water": 1.7, "cooked_pasta": 0.5})
    sim.step(120)
    goal = "content_transfilled(some(entity,[type(cooking_pot)]),some(entity,[type(colander)]))"
    result = Executive(sim, kb, Trace()).run(goal, 1, time_limit=sim.time + 200)
    assert result.success, result.failure
    assert colander.content.get("cooked_pasta", 0.0) == pytest.approx(0.5, abs=0.01)
    assert sum(pot.content.values()) < 0.01          # the water ran through the colander
    _, _, _, roll, pitch = pose(sim, "cooking_pot")
    assert abs(roll) < 0.2 and abs(pitch) < 0.2      # tipped back upright in both hands
