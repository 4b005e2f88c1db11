"""Injected faults on the cupboard path: the monitors notice them and the recover slots
of the plans repair them, in the real simulator."""
from __future__ import annotations

import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.trace import Trace
from sim import FaultProfile, Sim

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
