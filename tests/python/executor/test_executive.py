"""The executive against the real knowledge base and the real simulator."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from executor.bridge import KnowledgeBase
from executor.executive import Executive
from executor.trace import Trace
from sim import FaultProfile, Sim

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def run(kb: KnowledgeBase, goal: str, seed: int = 0, time_limit: float = 120.0):
    sim = Sim(seed=seed, faults=FaultProfile.none())
    trace = Trace()
    try:
        result = Executive(sim, kb, trace).run(goal, seed, time_limit=time_limit)
    finally:
        sim.close()
    return result, trace


def test_an_achieve_is_skipped_when_its_goal_holds(kb):
    result, trace = run(kb, "arms_idle")
    assert result.success
    assert [e.data["reason"] for e in trace.of_kind("skip")] == ["goal holds"]
    assert not [e for e in trace.of_kind("start") if e.data["kind"] == "perform"]


def test_a_basic_goal_runs_in_the_simulator_and_its_postcondition_is_checked(kb):
    result, trace = run(kb, "robot_at_pose([3.0, 2.4, 0.0])")
    assert result.success and result.sim_time_s > 0.5
    performs = [e for e in trace.of_kind("start") if e.data["kind"] == "perform"]
    assert [e.data["label"] for e in performs] == ["base_navigate"]


def test_looking_at_a_place_makes_beliefs_from_percepts(kb):
    result, _ = run(kb, "place_inspected(worktop)")
    assert result.success
    types = {row["T"] for row in kb.solutions("beliefs:object_type(_O, T)")}
    assert {"colander", "cooking_pot"} <= types


def test_an_unrecovered_failure_propagates_to_the_parent_plan(kb):
    result, trace = run(kb, "robot_at_pose([0.05, 0.05, 0.0])")
    assert not result.success
    assert result.failure["kind"] == "location_unreachable"
    decisions = [e.data["decision"] for e in trace.of_kind("recover")]
    assert decisions and set(decisions) == {"propagate"}


def test_failures_are_reported_to_prolog_as_facts(kb):
    run(kb, "robot_at_pose([0.05, 0.05, 0.0])")
    kinds = [row["K"] for row in kb.solutions("beliefs:failure(_I, K, _G, _T, _C)")]
    assert "location_unreachable" in kinds


def test_the_same_seed_gives_the_same_trace(kb):
    _, first = run(kb, "place_inspected(table)", seed=4)
    _, second = run(kb, "place_inspected(table)", seed=4)
    assert first.lines() == second.lines()


def chores(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "executor", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)


def test_cli_run_json_has_the_summary_keys():
    proc = chores("run", "robot_at_pose", "--pose", "[2.8, 2.4, 0.0]", "--faults", "none", "--json")
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout)
    assert {"goal", "seed", "success", "sim_time_s", "wall_time_s", "failures", "injected_faults"} <= set(summary)
    assert summary["success"] is True


def test_cli_unknown_goal_exits_2_and_names_it():
    proc = chores("run", "fly_to_the_moon", "--faults", "none")
    assert proc.returncode == 2
    assert "fly_to_the_moon" in proc.stderr


def test_cli_malformed_designator_exits_2():
    proc = chores("run", "entity_placed_at_location", "--entity", "some(robot,[type(cup)])",
                  "--location", "some(location,[on(table)])", "--faults", "none")
    assert proc.returncode == 2
    assert "robot" in proc.stderr


def test_cli_query_prints_solutions_as_json():
    proc = chores("query", "subclass_of(cup, C)")
    assert proc.returncode == 0, proc.stderr
    supers = {row["C"] for row in json.loads(proc.stdout)}
    assert {"cup", "dishes", "entity"} <= supers


def test_cli_plan_tree_shows_the_hierarchy():
    proc = chores("plan", "set_the_table", "--tree")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0] == "set_the_table"
    depth = max(len(line) - len(line.lstrip()) for line in lines) // 2 + 1
    assert depth >= 7
