"""Plan transformations: selected on the command line and printed as they will run. The
transformed table setting for two runs in the real simulator in test_activities.py."""
from __future__ import annotations

import json

import pytest

from executor.bridge import KBError, KnowledgeBase
from executor.cli import main
from executor.runs import transformation_names

RULES = ["reordered_items", "both_hands", "container_left_open"]
TWO = "set_the_table([alice, bob])"


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return KnowledgeBase()


def test_the_names_come_from_the_rules(kb):
    declared = [str(s["N"]) for s in kb.solutions("transformations:transformation(N, _)")]
    assert declared == RULES
    assert transformation_names(kb, "default") == RULES
    assert transformation_names(kb, "none") == []
    assert transformation_names(kb, "container_left_open,both_hands") == ["both_hands", "container_left_open"]


@pytest.mark.parametrize("command", [
    ["run", "set_the_table([alice])"],
    ["trials", "set_the_table([alice])", "--seeds", "0-1", "--jobs", "1"],
])
def test_an_unknown_transformation_exits_2_naming_it_and_the_known(capsys, command):
    assert main([*command, "--transform", "both_hands,two_arms"]) == 2
    err = capsys.readouterr().err
    assert "Unknown transformation two_arms" in err
    assert "reordered_items, both_hands, container_left_open" in err


def test_plan_transformed_prints_the_trips(capsys):
    assert main(["plan", TWO, "--transformed"]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"plan of {TWO}, as it will run:")
    plan = out.split("transformations applied:")[0]
    assert plan.count("try_in_order(") == 4                # four trips of two things each
    assert plan.count("achieve(entity_picked_up(") == 8
    assert "transformations applied: 3:" in out
    assert [line[2:] for line in out.splitlines() if line.startswith("- ")] == RULES


def test_plan_transformed_none_is_the_plan_as_written(capsys):
    assert main(["plan", TWO, "--transformed", "--transform", "none"]) == 0
    out = capsys.readouterr().out
    assert "try_in_order(" not in out and out.count("achieve(cover_placed(") == 8
    assert "transformations applied: 0" in out


def test_plan_transformed_wants_a_goal_term(capsys):
    assert main(["plan", "no_such_goal(x)", "--transformed"]) == 2
    assert "--transformed needs a goal term" in capsys.readouterr().err


def test_a_run_records_the_rules_and_a_plan_they_do_not_match_runs_as_written(tmp_path, capsys):
    trace = tmp_path / "trace.jsonl"
    assert main(["run", "robot_at_pose", "--pose", "[2.8, 2.4, 0.0]", "--faults", "none", "--json",
                 "--trace", str(trace)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["transformations"] == RULES and summary["success"] is True
    assert not [line for line in trace.read_text().splitlines() if '"event": "transform"' in line]


def test_an_unknown_name_reaches_python_as_an_error(kb):
    with pytest.raises(KBError, match="Unknown transformation two_arms"):
        transformation_names(kb, "two_arms")
