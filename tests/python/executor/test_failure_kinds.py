"""The failure kinds are declared once, in ``prolog/failure_kinds.pl``: a kind that a user's
file adds there is known to plan_check, to the reports and to the Python executive, with
no change to the project's code.

The run is a process of its own: a file consulted into this process's Prolog would stay
for the other tests."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from executor.bridge import KnowledgeBase
from executor.failures import Failure, failure_kinds

ROOT = Path(__file__).resolve().parents[3]

IMPATIENT = """\
:- multifile plans:plan/2.

failure_kinds:failure_kind(patience_lost, "The robot waited for what did not come.").

plans:plan(camera_waited,
    plan{ level: higher_level,
          subgoals: seq([ achieve(camera_pointed(0.0, 0.3, 1.0)),
                          wait_for(>(time, 1.0e9), 0.5, patience_lost) ]),
          description: "Look down and wait half a second for what does not come."
        }).
"""


def test_python_reads_the_kinds_from_the_table():
    KnowledgeBase()
    kinds = failure_kinds()
    assert kinds[:2] == ("entity_lost", "grip_failure") and "location_occupied" in kinds
    assert Failure("location_occupied").kind == "location_occupied"
    try:
        Failure("boredom")
    except ValueError as error:
        assert "unknown failure kind 'boredom'" in str(error)
    else:
        raise AssertionError("a kind outside the table was accepted")


def test_a_kind_added_by_a_users_file_is_raised_and_counted(tmp_path):
    plan = tmp_path / "impatient.pl"
    plan.write_text(IMPATIENT)
    ran = subprocess.run([sys.executable, "-m", "executor", "run", "camera_waited", "--load", str(plan),
                          "--faults", "none", "--json"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    summary = json.loads(ran.stdout)
    assert summary["success"] is False, ran.stderr
    assert summary["ended_by"] == "patience_lost"
    assert summary["failure_kinds"]["patience_lost"]["raised"] == 1
