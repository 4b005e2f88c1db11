"""The summary of a batch: Wilson's interval, success as the ground truth has it, kinds."""
from __future__ import annotations

import pytest

from executor.accounting import ended_by, failure_kinds
from executor.batch import latest_per_seed, summarize, wilson_interval


def trial(seed: int, success: bool, verified: bool | None, kinds: dict | None = None,
          ended: str | None = None, **extra) -> dict:
    return {"goal": "g", "seed": seed, "success": success, "verified": verified,
            "failure_kinds": kinds or {}, "ended_by": ended, "sim_time_s": 10.0 * (seed + 1),
            "wall_time_s": 1.0, **extra}


def test_wilson_interval_of_86_in_100():
    low, high = wilson_interval(86, 100)
    assert low == pytest.approx(0.7786, abs=1e-4) and high == pytest.approx(0.9147, abs=1e-4)
    assert wilson_interval(0, 0) == (0.0, 1.0)
    assert wilson_interval(5, 5)[1] == 1.0


def test_a_success_needs_the_ground_truth_where_it_was_checked():
    records = [trial(0, True, True), trial(1, True, False), trial(2, True, None),
               trial(3, False, True, ended="grip_failure"), trial(4, False, None, ended="time_limit")]
    summary = summarize("g", records)
    assert summary.succeeded == 2          # seeds 0 and 2
    assert summary.believed_not_verified == 1 and summary.verified_not_believed == 1
    assert summary.unchecked == 2
    assert summary.mean_sim_time_s == pytest.approx(30.0)


def test_failures_are_summed_per_kind():
    records = [trial(0, True, None, {"grip_failure": {"raised": 2, "recovered": 2}}),
               trial(1, False, None, {"grip_failure": {"raised": 1, "recovered": 0},
                                      "entity_lost": {"raised": 1, "recovered": 1}}, ended="grip_failure"),
               trial(2, False, None, ended="error", error="the worker process died")]
    kinds = {k.kind: (k.raised, k.recovered, k.ended) for k in summarize("g", records).kinds}
    assert kinds == {"entity_lost": (1, 1, 0), "grip_failure": (3, 2, 1), "error": (0, 0, 1)}
    assert summarize("g", records).crashed == 1


def test_a_trials_accounting():
    failures = [{"kind": "grip_failure", "recovered": True}, {"kind": "grip_failure", "recovered": False},
                {"kind": "entity_lost", "recovered": True}]
    assert failure_kinds(failures) == {"entity_lost": {"raised": 1, "recovered": 1},
                                       "grip_failure": {"raised": 2, "recovered": 1}}
    assert ended_by(True, None) is None
    assert ended_by(False, {"kind": "grip_failure"}) == "grip_failure"
    assert ended_by(False, None) == "time_limit"
    assert ended_by(False, None, "boom") == "error"


def test_a_seed_run_again_counts_once_with_its_last_record():
    records = [trial(0, False, None), trial(1, True, None), trial(0, True, None)]
    latest = latest_per_seed(records)
    assert [r["seed"] for r in latest] == [0, 1] and latest[0]["success"] is True
