"""``chores plan``: a goal's plans slot by slot, and its subgoal hierarchy as text and DOT."""
from __future__ import annotations

import re

import pytest

from executor.bridge import KnowledgeBase
from executor.cli import main
from executor.hierarchy import build_hierarchy


@pytest.mark.parametrize("goal, first_line", [
    ("set_the_table", "plan 1 of 1: set_the_table(Persons)"),
    ("cover_placed", "plan 1 of 1: cover_placed(Person, Type)"),
    ("entity_picked_up", "plan 1 of 1: entity_picked_up(Entity, Hand)"),
    ("robot_at_pose([1.0, 2.0, 0.0])", "plan 1 of 1: robot_at_pose([1.0, 2.0, 0.0])"),
])
def test_plan_prints_the_slots_of_figure_3(capsys, goal, first_line):
    assert main(["plan", goal]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0] == first_line
    slots = re.findall(r"^  ([a-z-]+):", out, re.M)
    assert slots == ["level", "description", "inputs", "heuristics", "prepare", "subgoals",
                     "clean-up", "monitor", "recover"]


def test_plan_prints_each_alternative_in_turn(capsys):
    assert main(["plan", "entity_gripped"]) == 0
    out = capsys.readouterr().out
    assert "plan 1 of 2: entity_gripped(" in out and "plan 2 of 2: entity_gripped(" in out
    assert "level:       basic_manipulation" in out


def test_plan_of_an_unknown_goal_exits_2(capsys):
    assert main(["plan", "fly_to_the_moon"]) == 2
    assert "fly_to_the_moon" in capsys.readouterr().err


def test_dot_needs_the_tree(capsys):
    assert main(["plan", "set_the_table", "--format", "dot"]) == 2
    assert "--tree" in capsys.readouterr().err


def test_the_hierarchy_as_dot_labels_each_goal_with_its_level(capsys):
    assert main(["plan", "set_the_table([alice])", "--tree", "--format", "dot"]) == 0
    dot = capsys.readouterr().out
    assert dot.startswith('digraph "set_the_table" {')
    assert '"set_the_table" [label="set_the_table\\nactivity"' in dot
    assert '"entity_picked_up" [label="entity_picked_up\\nhigher level"' in dot
    assert '"arm_joints" [label="arm_joints\\nrobot interface"' in dot
    assert '"cover_placed" -> "entity_placed_at_location";' in dot


def test_the_hierarchy_is_as_deep_as_the_papers():
    hierarchy = build_hierarchy(KnowledgeBase(), "set_the_table")
    assert hierarchy.depth() >= 7
    assert hierarchy.levels["set_the_table"] == "activity"
    assert len(set(hierarchy.edges)) == len(hierarchy.edges)
