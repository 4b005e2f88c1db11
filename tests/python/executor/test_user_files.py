"""``--load FILE.pl``: a user's own plans, consulted into the knowledge base before anything
runs, checked with their file and line, run in the simulator with no project file changed.

Each case runs ``chores`` in a process of its own: a file consulted into this process's
Prolog would stay for the other tests."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]

NOD = """\
:- multifile plans:plan/2.

% Nod: look down, then ahead again.
plans:plan(camera_nodded,
    plan{ level: higher_level,
          subgoals: seq([ achieve(camera_pointed(0.0, 0.6, 1.0)),
                          achieve(camera_pointed(0.0, 0.0, 1.0)) ]),
          description: "Look down, then ahead again."
        }).
"""


def chores(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "executor", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)


def user_file(tmp_path: Path, name: str, text: str) -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_a_users_plan_is_shown_and_run_in_the_simulator(tmp_path):
    nod = user_file(tmp_path, "nod.pl", NOD)
    shown = chores("plan", "camera_nodded", "--load", nod)
    assert shown.returncode == 0, shown.stderr
    assert shown.stdout.splitlines()[0] == "plan 1 of 1: camera_nodded"
    ran = chores("run", "camera_nodded", "--load", nod, "--faults", "none", "--json")
    assert ran.returncode == 0, ran.stderr
    summary = json.loads(ran.stdout)
    assert summary["success"] is True and summary["goal"] == "camera_nodded"
    trials = chores("trials", "camera_nodded", "--load", nod, "--faults", "none", "--seeds", "0", "--jobs", "1")
    assert trials.returncode == 0, trials.stderr
    assert "1/1 trials succeeded" in trials.stdout
    assert chores("plan", "camera_nodded").returncode == 2   # not in the project


def test_a_syntax_error_names_the_file_and_line(tmp_path):
    bad = user_file(tmp_path, "bad.pl", ":- multifile plans:plan/2.\n\nplans:plan(broken, plan{ level: higher_level,\n"
                                        "     subgoals: seq([ achieve(camera_pointed(0.0, 0.6, 1.0) ]) }).\n")
    proc = chores("query", "true", "--load", bad)
    assert proc.returncode == 2
    assert f"{bad}:4:" in proc.stderr and "Syntax error" in proc.stderr


BAD_PLANS = {
    "flying": ("plans:plan(flying,\n    plan{ level: higher_level, subgoals: achieve(robot_flying) }).\n",
               ":3: in the plan for flying: no plan achieves robot_flying"),
    "levelless": ("plans:plan(levelless, plan{ subgoals: seq([]) }).\n",
                  ":3: in the plan for levelless: the plan has no level slot"),
}


@pytest.mark.parametrize("goal", sorted(BAD_PLANS))
def test_a_bad_plan_names_the_file_and_line(tmp_path, goal):
    clause, message = BAD_PLANS[goal]
    bad = user_file(tmp_path, f"{goal}.pl", ":- multifile plans:plan/2.\n\n" + clause)
    proc = chores("plan", goal, "--load", bad)
    assert proc.returncode == 2
    assert bad + message in proc.stderr


def test_a_missing_file_is_refused(tmp_path):
    proc = chores("run", "camera_nodded", "--load", str(tmp_path / "none.pl"))
    assert proc.returncode == 2 and "--load" in proc.stderr and "no such file" in proc.stderr
