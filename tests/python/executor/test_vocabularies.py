"""The basic goals and the control structures are declared once, in Prolog
(``prolog/robot_interface.pl``, ``prolog/control_structures.pl``): Python builds its
dispatch, its statistics rows and its check of the simulator from those tables.

A scratch copy of the knowledge base is loaded in a process of its own: Prolog is one per
process, and the copy's tables would stay for the other tests."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from executor.bridge import KnowledgeBase
from executor.failures import PlanError
from executor.interpreter import BUILDERS, Interpreter
from executor.statistics import plan_classes
from executor.vocabulary import ControlStructure, RobotMismatch, check_robot_goals
from sim.robot import Robot

ROOT = Path(__file__).resolve().parents[3]

READ_THE_COPY = """\
import json, sys
from pathlib import Path
from executor.bridge import KnowledgeBase
from executor.vocabulary import RobotMismatch, check_robot_goals
from sim.robot import Robot
kb = KnowledgeBase(files=(Path(sys.argv[1]),))
try:
    check_robot_goals(kb.basic_goals, Robot.GOALS)
    problem = ""
except RobotMismatch as error:
    problem = str(error)
print(json.dumps({"gripper": list(kb.basic_goals["gripper"].params), "problem": problem}))
"""


def test_python_reads_the_tables():
    kb = KnowledgeBase()
    assert list(kb.basic_goals)[:2] == ["base_navigate", "base_turn"]
    assert kb.basic_goals["arms_pose"].channel == "both_arms"
    assert plan_classes(kb.basic_goals) == ("navigation", "turning", "left arm", "right arm")
    run_by = {cs.name: cs.run_by for cs in kb.control_structures}
    assert run_by["monitor"] == "executive" and run_by["for_each"] == "expansion"
    check_robot_goals(kb.basic_goals, Robot.GOALS)


def test_a_parameter_added_to_the_table_is_seen_by_python(tmp_path):
    shutil.copytree(ROOT / "prolog", tmp_path / "prolog")
    table = tmp_path / "prolog" / "robot_interface.pl"
    text = table.read_text()
    assert "[hand, position, velocity, end_velocity], hand" in text
    table.write_text(text.replace("[hand, position, velocity, end_velocity], hand",
                                  "[hand, position, velocity, end_velocity, force], hand"))
    ran = subprocess.run([sys.executable, "-c", READ_THE_COPY, str(tmp_path / "prolog" / "kb.pl")],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    seen = json.loads(ran.stdout)
    assert seen["gripper"] == ["hand", "position", "velocity", "end_velocity", "force"], ran.stderr
    # the simulator's gripper does not read it yet: the executive would refuse to start
    assert "gripper: the table's parameters are hand, position, velocity, end_velocity, force" in seen["problem"]


def test_the_interpreter_refuses_a_control_structure_it_has_no_class_for():
    class Tables:
        control_structures = (ControlStructure("seq", 1, "executive"), ControlStructure("juggle", 2, "executive"),
                              ControlStructure("for_each", 2, "expansion"))
        basic_goals: dict = {}

    with pytest.raises(PlanError, match="juggle"):
        Interpreter(Tables(), robot=None, fluents=None, perceive_now=lambda: None, odometer=dict)
    assert "juggle" not in BUILDERS and "for_each" not in BUILDERS


def test_a_robot_that_does_not_run_the_table_is_refused():
    kb = KnowledgeBase()
    registry = dict(Robot.GOALS)
    del registry["camera"]
    with pytest.raises(RobotMismatch, match="no controller for the basic goal 'camera'"):
        check_robot_goals(kb.basic_goals, registry)
