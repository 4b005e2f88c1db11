"""Executor overhead: wall time of a run over the time spent in stepSimulation for the
same steps, and the per-tick reasoning time of the executive (beliefs, fluents, one step
of the task tree; without the simulated sensors, the robot interface's own motion
planning and the geometric oracle's kinematics, which are reported apart), measured in one run of the cupboard path with no faults injected.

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

GOAL = "entity_placed_at_location(some(entity,[type(cup)]),some(location,[on(table)]))"


def main() -> None:
    kb = KnowledgeBase()
    sim = Sim(seed=0, faults=FaultProfile.none())
    executive = Executive(sim, kb)
    result = executive.run(GOAL, seed=0, time_limit=300.0, measure_ticks=True)
    sim.close()
    ticks = sorted(executive.tick_seconds)
    p50 = statistics.median(ticks)
    p99 = ticks[int(0.99 * (len(ticks) - 1))]
    planning = executive.interpreter.robot_start_seconds
    print(f"{GOAL}: success={result.success}, simulated {result.sim_time_s:.1f} s, "
          f"{result.ticks} control ticks, wall {result.wall_time_s:.2f} s")
    print(f"executor overhead (wall / stepSimulation): {result.wall_time_s / result.step_time_s:.2f} "
          f"(target <= 1.15); of the wall time: stepSimulation {result.step_time_s:.2f} s, "
          f"the robot interface's motion planning {planning:.2f} s, "
          f"the geometric oracle's kinematics {sim.oracle_seconds:.2f} s")
    print(f"per-tick reasoning: median {p50 * 1e6:.0f} us, p99 {p99 * 1e6:.0f} us (target <= 100 us), "
          f"max {ticks[-1] * 1e6:.0f} us = {ticks[-1] / p50:.0f} x median (target <= 5)")


if __name__ == "__main__":
    main()
