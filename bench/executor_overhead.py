"""Executor overhead: wall time of a run over the time spent in stepSimulation for the
same steps, and the per-tick reasoning time (state to beliefs and fluents, perception
intake, one step of the task tree), measured in one run.

Targets (issue: plan executive): overhead at most 1.15; per-tick reasoning p99 at most
100 µs; slowest tick at most 5 times the median. Prints figures; asserts nothing.

    .venv/bin/python bench/executor_overhead.py
"""
from __future__ import annotations

import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))

from executor.bridge import KnowledgeBase  # noqa: E402
from executor.executive import Executive  # noqa: E402
from sim import FaultProfile, Sim  # noqa: E402

GOALS = ["place_inspected(table)", "place_inspected(worktop)", "robot_at_pose([2.5, 2.4, 0.0])"]


def main() -> None:
    kb = KnowledgeBase()
    sim = Sim(seed=0, faults=FaultProfile.none())
    executive = Executive(sim, kb)
    wall = steps = 0.0
    for goal in GOALS:
        result = executive.run(goal, seed=0, time_limit=sim.time + 120.0, measure_ticks=True)
        wall += result.wall_time_s
        steps += result.step_time_s
        print(f"{goal}: success={result.success} sim {result.sim_time_s:.1f} s, "
              f"{result.ticks} ticks, wall {result.wall_time_s:.2f} s")
    sim.close()
    ticks = sorted(executive.tick_seconds)
    p50 = statistics.median(ticks)
    p99 = ticks[int(0.99 * (len(ticks) - 1))]
    print(f"executor overhead (wall / stepSimulation): {wall / steps:.3f}  (target <= 1.15)")
    print(f"per-tick reasoning: median {p50 * 1e6:.1f} us, p99 {p99 * 1e6:.1f} us (target <= 100 us), "
          f"max {ticks[-1] * 1e6:.1f} us = {ticks[-1] / p50:.1f} x median (target <= 5)")


if __name__ == "__main__":
    main()
