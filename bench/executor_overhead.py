"""Executor overhead and physics rate on the cupboard path, and the real-time factor of
setting the table, each measured in one run with no faults injected.

The cupboard path gives the wall time over the time spent in stepSimulation for the
same steps, the physics rate (simulated steps per second of stepSimulation) and the
per-tick reasoning time of the executive (beliefs, fluents, one step of the task tree;
without the simulated sensors, the robot interface's own motion planning and the
geometric oracle's kinematics, which are reported apart). `set_the_table([alice])` gives
simulated seconds over wall seconds.

Targets (issue 13): overhead at most 1.10; at least 4,000 steps/s; per-tick reasoning
p99 at most 100 µs; slowest tick at most 5 times the median; real-time factor at least
15. Prints figures, merges its keys into bench/results.json; asserts nothing.

    .venv/bin/python bench/executor_overhead.py
"""
from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from executor.bridge import KnowledgeBase  # noqa: E402
from executor.executive import Executive  # noqa: E402
from sim import FaultProfile, Sim  # noqa: E402

CUPBOARD_PATH = "entity_placed_at_location(some(entity,[type(cup)]),some(location,[on(table)]))"
SET_THE_TABLE = "set_the_table([alice])"
RESULTS = ROOT / "bench" / "results.json"


def cupboard_path(kb: KnowledgeBase) -> dict[str, float]:
    sim = Sim(seed=0, faults=FaultProfile.none())
    executive = Executive(sim, kb)
    result = executive.run(CUPBOARD_PATH, seed=0, time_limit=300.0, measure_ticks=True)
    steps = sim.steps
    sim.close()
    ticks = sorted(executive.tick_seconds)
    p50 = statistics.median(ticks)
    p99 = ticks[int(0.99 * (len(ticks) - 1))]
    planning = executive.interpreter.robot_start_seconds
    overhead = result.wall_time_s / result.step_time_s
    rate = steps / result.step_time_s
    print(f"{CUPBOARD_PATH}: success={result.success}, simulated {result.sim_time_s:.1f} s, "
          f"{result.ticks} control ticks, wall {result.wall_time_s:.2f} s")
    print(f"executor overhead (wall / stepSimulation): {overhead:.2f} (target <= 1.10); of the wall time: "
          f"stepSimulation {result.step_time_s:.2f} s, the robot interface's motion planning {planning:.2f} s, "
          f"the geometric oracle's kinematics {sim.oracle_seconds:.2f} s")
    print(f"physics: {rate:.0f} steps/s of stepSimulation (target >= 4000)")
    print(f"per-tick reasoning: median {p50 * 1e6:.0f} us, p99 {p99 * 1e6:.0f} us (target <= 100 us), "
          f"max {ticks[-1] * 1e6:.0f} us = {ticks[-1] / p50:.0f} x median (target <= 5)")
    return {"executor_overhead_ratio": round(overhead, 3), "step_rate_full_scene": round(rate),
            "tick_p99_us": round(p99 * 1e6, 1), "tick_max_over_median": round(ticks[-1] / p50, 1)}


def set_the_table(kb: KnowledgeBase) -> dict[str, float]:
    sim = Sim(seed=1, faults=FaultProfile.none())
    result = Executive(sim, kb).run(SET_THE_TABLE, seed=1)
    sim.close()
    factor = result.sim_time_s / result.wall_time_s
    print(f"{SET_THE_TABLE}: success={result.success}, simulated {result.sim_time_s:.1f} s, "
          f"wall {result.wall_time_s:.2f} s: {factor:.1f} x real time (target >= 15)")
    return {"realtime_factor_set_the_table": round(factor, 2)}


def merge(keys: dict[str, float]) -> None:
    """Write the keys into bench/results.json, keeping the other benchmarks' keys."""
    results = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    results.update(keys)
    RESULTS.write_text(json.dumps(results, indent=2, sort_keys=True) + "\n")


def main() -> int:
    kb = KnowledgeBase()
    merge({**cupboard_path(kb), **set_the_table(kb)})
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
