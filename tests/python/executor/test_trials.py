"""Trials at scale: the same per-seed results from one worker, two workers and Ray, as
``chores run``; a batch killed halfway resumed; crashes recorded; bad input refused.

The goal is a short drive that ends turning on the spot, so that each trial takes a few
seconds and the turning row of Figure 8 has something to count.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from executor.cli import main
from executor.pool import LocalPool
from executor.runs import RunSettings
from executor.trials import TrialConfig

ROOT = Path(__file__).resolve().parents[3]
GOAL = "robot_at_pose([2.0, 2.0, 3.0])"
SEEDS = [0, 1]


def chores(*args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "executor", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=timeout)


def by_seed(path: Path) -> dict[int, dict]:
    """The trials of a file by seed, without the wall time (the one thing that varies)."""
    records = [json.loads(line) for line in path.read_text().splitlines()]
    return {r["seed"]: {k: v for k, v in r.items() if k != "wall_time_s"} for r in records}


@pytest.fixture(scope="module")
def batches(tmp_path_factory) -> Path:
    """The same seeds as trials of one worker, of two and of Ray, with their traces, and
    the last seed as ``chores run``."""
    tmp = tmp_path_factory.mktemp("trials")
    runs = {"one": ["--jobs", "1"], "two": ["--jobs", "2"], "ray": ["--engine", "ray", "--jobs", "2"]}
    for name, options in runs.items():
        proc = chores("trials", GOAL, "--seeds", "0-1", *options, "--out", str(tmp / f"{name}.jsonl"),
                      "--trace-dir", str(tmp / name), "--json")
        assert proc.returncode == 0, proc.stderr
        assert json.loads(proc.stdout)["trials"] == len(SEEDS)
    proc = chores("run", GOAL, "--seed", "1", "--json", "--trace", str(tmp / "run.jsonl"))
    assert proc.returncode == 0, proc.stderr
    (tmp / "run.json").write_text(proc.stdout.splitlines()[0])
    return tmp


def test_one_worker_two_workers_and_ray_give_the_same_trials(batches):
    one, two, ray = (by_seed(batches / f"{n}.jsonl") for n in ("one", "two", "ray"))
    assert sorted(one) == SEEDS
    assert one == two == ray
    assert one[0]["injected_faults"] != one[1]["injected_faults"]   # the seeds differ


def test_a_trial_equals_chores_run_of_its_seed_and_traces_alike(batches):
    run = json.loads((batches / "run.json").read_text())
    run.pop("wall_time_s")
    # seed 1 ran second in the one worker: what ran before it changed nothing
    assert by_seed(batches / "one.jsonl")[1] == run
    trace = (batches / "run.jsonl").read_text()
    assert all((batches / n / "seed-1.jsonl").read_text() == trace for n in ("one", "two", "ray"))


def test_turning_on_the_spot_is_counted_and_agrees_with_the_odometry(batches):
    trial = by_seed(batches / "one.jsonl")[0]
    turning, navigation = trial["statistics"]["turning"], trial["statistics"]["navigation"]
    assert turning["count"] >= 1 and turning["duration_s"] > 0
    assert turning["sum"] == pytest.approx(trial["odometry"]["turn_deg"], abs=0.01)
    assert navigation["sum"] == pytest.approx(trial["odometry"]["base_m"], abs=0.01)
    assert trial["failure_kinds"] == {} and trial["ended_by"] is None


def test_report_draws_a_timeline_and_plan_an_svg(batches, tmp_path):
    import matplotlib.image
    import xml.etree.ElementTree as ET
    trace = batches / "run.jsonl"
    png = tmp_path / "timeline.png"
    proc = chores("report", str(trace), "--plot", str(png), "--json")
    assert proc.returncode == 0, proc.stderr
    rows = json.loads(proc.stdout)
    assert set(rows) == {"navigation", "turning", "left arm", "right arm"}
    assert set(rows["turning"]) == {"duration_s", "count", "sum", "unit"} and rows["turning"]["count"] >= 1
    height, width = matplotlib.image.imread(png).shape[:2]
    assert width >= 800 and height >= 200
    svg = tmp_path / "hierarchy.svg"
    assert main(["plan", "set_the_table", "--tree", "--format", "svg", "--out", str(svg)]) == 0
    root = ET.parse(svg).getroot()
    assert root.tag.endswith("svg")
    texts = " ".join(t.text or "" for t in root.iter() if t.tag.endswith("text"))
    assert "set_the_table" in texts and "activity" in texts and "robot interface" in texts


def test_report_of_trials_summarizes_and_plots(batches, tmp_path, capsys):
    png = tmp_path / "kinds.png"
    assert main(["report", str(batches / "two.jsonl"), "--json", "--plot", str(png)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["trials"] == 2 and summary["succeeded"] == 2
    assert 0.2 < summary["interval"][0] < 1.0 == summary["interval"][1]
    assert png.stat().st_size > 1000


def _children(pid: int) -> list[int]:
    """The processes whose parent is ``pid``."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.append(int(entry.name))
    return found


def _running(pid: int) -> bool:
    """The process is there and not a zombie (dead, waiting to be reaped)."""
    try:
        stat = (Path("/proc") / str(pid) / "stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def test_a_batch_killed_halfway_resumes_with_every_seed_once(tmp_path):
    out = tmp_path / "trials.jsonl"
    args = [sys.executable, "-m", "executor", "trials", GOAL, "--seeds", "0-2", "--jobs", "1",
            "--out", str(out)]
    batch = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not out.exists() or out.read_text().count("\n") < 1):
        time.sleep(0.05)
    workers = _children(batch.pid)
    batch.send_signal(signal.SIGKILL)
    batch.wait()
    assert out.read_text().count("\n") == 1
    with out.open("a") as f:            # as if it had died in the middle of a line
        f.write('{"goal": "robot_at_pose([2.0, 2.0, 3.0])", "seed": 1, "succ')
    proc = chores("trials", GOAL, "--seeds", "0-2", "--jobs", "1", "--out", str(out), "--resume")
    assert proc.returncode == 0, proc.stderr
    assert sorted(by_seed(out)) == [0, 1, 2]
    assert len(out.read_text().splitlines()) == 3
    assert not [pid for pid in workers if _running(pid)]


def test_a_dead_worker_and_a_raising_trial_are_failed_trials(tmp_path):
    settings = RunSettings(world=ROOT / "models" / "kitchen.json", faults="none")
    with LocalPool(TrialConfig(GOAL, settings), jobs=1) as pool:
        def kill_first_worker() -> None:
            while not pool.worker_pids():
                time.sleep(0.05)
            os.kill(pool.worker_pids()[0], signal.SIGKILL)
        threading.Thread(target=kill_first_worker, daemon=True).start()
        records = {r["seed"]: r for r in pool.run([0, 1])}
    assert "died (killed by SIGKILL)" in records[0]["error"] and records[0]["ended_by"] == "error"
    assert records[1]["success"] is True and "error" not in records[1]
    broken = RunSettings(world=tmp_path / "missing.json", faults="none")
    with LocalPool(TrialConfig(GOAL, broken), jobs=1) as pool:
        records = {r["seed"]: r for r in pool.run([0, 1])}
    assert sorted(records) == [0, 1]
    assert all(not r["success"] and "missing.json" in r["error"] for r in records.values())


@pytest.mark.parametrize("options, message", [
    (["--jobs", "0"], "at least 1"),
    (["--seeds", "5-2"], "no seeds"),
    (["--seeds", "1-x"], "A-B"),
    (["--seeds", ""], "A-B"),
    (["--engine", "ray", "--address", "127.0.0.1:1"], "no Ray cluster reachable"),
    (["--resume"], "--out"),
])
def test_bad_trials_input_exits_2_and_leaves_the_results_file(tmp_path, capsys, options, message):
    out = tmp_path / "trials.jsonl"
    out.write_text('{"goal": "robot_at_pose([2.0, 2.0, 3.0])", "seed": 7, "success": true}\n')
    before = out.read_bytes()
    argv = ["trials", GOAL, *options] + ([] if options == ["--resume"] else ["--out", str(out)])
    assert exit_code(argv) == 2
    assert message in capsys.readouterr().err
    assert out.read_bytes() == before


def exit_code(argv: list[str]) -> int:
    """main's exit code, also where argparse exits for a bad option."""
    try:
        return main(argv)
    except SystemExit as exit_:
        return int(exit_.code)


@pytest.mark.parametrize("content, message", [
    (None, "no such file"),
    ('{"event": "start", "task": 1, "t": 0.0}\n{"seed": 1, "success": true, "goal": "g"}\n', "neither"),
    ("not json\n", "not a JSON line"),
    ("", "no complete record"),
])
def test_bad_report_input_exits_2(tmp_path, capsys, content, message):
    path = tmp_path / "file.jsonl"
    if content is not None:
        path.write_text(content)
    assert main(["report", str(path)]) == 2
    assert message in capsys.readouterr().err


def test_trials_refuse_an_out_file_of_another_goal_or_kind(tmp_path, capsys):
    out = tmp_path / "trials.jsonl"
    out.write_text('{"event": "start", "task": 1, "t": 0.0}\n')
    assert main(["trials", GOAL, "--seeds", "0", "--out", str(out)]) == 2
    assert "is a trace" in capsys.readouterr().err
    out.write_text('{"goal": "arms_idle", "seed": 0, "success": true}\n')
    assert main(["trials", GOAL, "--seeds", "0", "--out", str(out)]) == 2
    assert "arms_idle" in capsys.readouterr().err
    assert out.read_text() == '{"goal": "arms_idle", "seed": 0, "success": true}\n'


def test_workers_start_with_one_thread_per_numerical_library(monkeypatch):
    from executor.pool import THREAD_VARIABLES, _one_thread_each
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    monkeypatch.setenv("OMP_NUM_THREADS", "3")     # the caller's choice is kept
    with _one_thread_each():
        inside = {name: os.environ.get(name) for name in THREAD_VARIABLES}
    assert inside["OPENBLAS_NUM_THREADS"] == "1" and inside["OMP_NUM_THREADS"] == "3"
    assert "OPENBLAS_NUM_THREADS" not in os.environ and os.environ["OMP_NUM_THREADS"] == "3"
