"""Injected faults on the cupboard path and on a cover: the monitors notice them and the
recover slots of the plans repair them, in the real simulator."""
from __future__ import annotations

import math

import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.trace import Trace
from ground_truth import pose
from sim import FaultProfile, Sim
from sim.verification import goal_verdict, held_things, open_containers

GOAL = "entity_placed_at_location(some(entity,[type(cup)]),some(location,[on(table)]))"


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def run_with(kb: KnowledgeBase, seed: int, **fault: dict) -> tuple:
    sim = Sim(seed=seed, faults=FaultProfile.none().with_overrides(**fault))
    trace = Trace()
    try:
        result = Executive(sim, kb, trace).run(GOAL, seed, time_limit=400)
        door = sim.part_position("cupboard_door")
    finally:
        sim.close()
    return result, door, trace


@pytest.mark.parametrize("fault, kind", [
    ({"sticky_door": {"probability": 1.0, "doors": ["cupboard_door"]}}, "container_stuck"),
])
def test_an_injected_fault_is_noticed_and_recovered(kb, fault, kind):
    result, door, _ = run_with(kb, 2, **fault)
    injected = {f["kind"] for f in result.injected_faults}
    assert injected == {next(iter(fault))}
    assert result.success, result.failure
    assert abs(door) < 0.1
    assert any(f["kind"] == kind and f["recovered"] for f in result.failures)


def test_a_slip_is_noticed_by_the_touch_monitor_and_retried(kb):
    result, _, trace = run_with(kb, 6, slip={"probability": 1.0, "delay_s": [0.3, 0.6]})
    assert "slip" in {f["kind"] for f in result.injected_faults}
    decisions = {(e.data["failure"], e.data["decision"]) for e in trace.of_kind("recover")}
    assert ("entity_lost", "retry") in decisions


def test_a_littered_cover_spot_is_cleared_and_the_cover_laid(kb):
    """A dirty cup left on Alice's cover: putting her plate there fails as
    location_occupied, the plan takes the cup away and lays the cover, checked on the
    simulator's ground truth (her seat is the one the fault chose for seed 0)."""
    goal = "set_the_table([alice])"
    litter = {"probability": 1.0, "type": "cup", "colour": "yellow", "status": "dirty"}
    sim = Sim(seed=0, faults=FaultProfile.none().with_overrides(littered_spot=litter))
    try:
        result = Executive(sim, kb, Trace()).run(goal, 0, time_limit=900, transform="default")
        [fault] = [f for f in result.injected_faults if f["kind"] == "littered_spot"]
        assert fault["detail"]["seat"] == "seat_south"
        assert result.success, result.failure
        assert any(f["kind"] == "location_occupied" and f["recovered"] for f in result.failures), result.failures
        sim.step(120)
        verdict = goal_verdict(sim, goal)
        assert verdict is not None and verdict.holds, verdict
        x, y, _, _, _ = pose(sim, fault["detail"]["object"])
        assert math.dist((x, y), fault["detail"]["position"]) > 0.2
        assert open_containers(sim) == [] and held_things(sim) == []
    finally:
        sim.close()


def test_a_place_is_looked_at_from_beside_an_obstacle_in_front_of_it(kb):
    """A box left on the floor where the robot stands to look over the open shelf: it
    looks from beside the box instead, facing the shelf as it would have."""
    blocked = {"probability": 1.0, "positions": [[3.5, 2.1]]}
    sim = Sim(seed=0, faults=FaultProfile.none().with_overrides(blocked_passage=blocked))
    try:
        result = Executive(sim, kb, Trace()).run("place_inspected(open_shelf)", 0, time_limit=200)
        x, y, yaw = sim.robot.base_pose()
    finally:
        sim.close()
    assert [f["kind"] for f in result.injected_faults] == ["blocked_passage"]
    assert result.success, result.failure
    usual = kb.once("heuristics:view_pose(open_shelf, [X, Y, Yaw], _)")
    assert math.hypot(x - usual["X"], y - usual["Y"]) > 0.1
    assert abs(math.remainder(yaw - usual["Yaw"], 2 * math.pi)) < 0.05
