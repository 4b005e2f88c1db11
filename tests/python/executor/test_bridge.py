"""The janus bridge: queries give dicts, Prolog errors keep their message, Prolog calls
back into the project's Python."""
from __future__ import annotations

import pytest

from executor.bridge import KBError, KnowledgeBase


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def test_a_query_gives_its_bindings_as_a_dict(kb):
    answer = kb.once("plans:goal_level(N, L)", {"N": "entity_picked_up"})
    assert answer is not None and answer["L"] == "higher_level"


def test_all_solutions(kb):
    subs = {row["S"] for row in kb.solutions("plans:subgoal_of(N, S)", {"N": "entity_picked_up"})}
    assert {"entity_gripped", "entity_lifted", "enclosing_entity_opened"} <= subs


def test_a_failing_query_gives_none(kb):
    assert kb.once("plans:goal_level(N, _)", {"N": "no_such_goal"}) is None


def test_prolog_errors_keep_their_message(kb):
    with pytest.raises(KBError) as error:
        kb.once("executive:executive_plan(G, _)", {"G": "fly_to_the_moon"})
    assert "fly_to_the_moon" in str(error.value)


def test_a_plan_crosses_as_a_dict(kb):
    plan = kb.once("executive:executive_plan(G, P)", {"G": "robot_at_pose([1.0, 2.0, 0.5])"})["P"]
    assert plan["op"] == "with_failure_handling"
    perform = plan["body"]["children"][0]
    assert perform == {"op": "perform", "goal": "base_navigate",
                       "params": {"x": 1.0, "y": 2.0, "yaw": 0.5, "avoid": []}}   # nothing on the floor


def test_user_queries_cross_as_json_values(kb):
    answer = kb.once("executive:executive_query(Q, 5, S)", {"Q": "plans:goal_plan(robot_turned(1.0), P)"})
    solutions = answer["S"]
    assert len(solutions) == 1 and "perform(base_turn" in solutions[0]["P"]
