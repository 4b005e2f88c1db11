"""Trials in parallel: the wall time of 8 short trials in one worker process against two,
worker start-up included, and the peak resident memory of a worker.

A short trial is the shortest whole activity step: a cup fetched from the cupboard and
put on the table, without faults (about 70 s simulated, 5 s of wall time on one core),
so that every trial does the same work and the figure measures the pool, not the luck
of a seed. A worker's start-up (the interpreter, the knowledge base, the first scene)
takes about 0.6 s; with trials of a fraction of a second (a single drive) that start-up
would be most of what is measured.

Each batch runs REPEATS times, one worker and two in turn, and the shortest time of each
counts: a batch that shared its cores with something else for a while (another process,
the host of a virtual machine) would otherwise decide the ratio.

Targets (issue: evaluation at scale): ``worker_speedup_2_vs_1`` at least 1.8 on two
cores; ``peak_rss_mb_per_worker`` at most 400 MB. Prints the figures and merges them
into bench/results.json (other keys kept); asserts nothing.

    .venv/bin/python bench/trials_parallel.py
"""
from __future__ import annotations

import json
import resource
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

from executor.pool import LocalPool  # noqa: E402
from executor.runs import RunSettings  # noqa: E402
from executor.trials import TrialConfig  # noqa: E402

GOAL = "entity_placed_at_location(some(entity, [type(cup)]), some(location, [on(table)]))"
SEEDS = list(range(8))
REPEATS = 2
RESULTS = ROOT / "bench" / "results.json"


def batch_seconds(config: TrialConfig, jobs: int) -> tuple[float, int]:
    """Wall time of the batch in ``jobs`` workers, and how many trials succeeded."""
    started = time.perf_counter()
    with LocalPool(config, jobs) as pool:
        records = list(pool.run(SEEDS))
    return time.perf_counter() - started, sum(r["success"] for r in records)


def main() -> int:
    config = TrialConfig(GOAL, RunSettings(world=ROOT / "models" / "kitchen.json", faults="none"))
    times: dict[int, list[float]] = {1: [], 2: []}
    succeeded: dict[int, int] = {}
    for _ in range(REPEATS):
        for jobs in (1, 2):
            seconds, succeeded[jobs] = batch_seconds(config, jobs)
            times[jobs].append(seconds)
    (one, ok_one), (two, ok_two) = ((min(times[j]), succeeded[j]) for j in (1, 2))
    # the largest resident set of any process this one has waited for: the workers
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    figures = {"worker_speedup_2_vs_1": round(one / two, 3), "peak_rss_mb_per_worker": round(peak_mb, 1)}
    print(f"{len(SEEDS)} trials of {GOAL}, best of {REPEATS}: one worker {one:.1f} s ({ok_one} succeeded; "
          f"runs {', '.join(f'{t:.1f}' for t in times[1])}), two workers {two:.1f} s ({ok_two} succeeded; "
          f"runs {', '.join(f'{t:.1f}' for t in times[2])})")
    print(f"worker_speedup_2_vs_1 {figures['worker_speedup_2_vs_1']:.2f} (target >= 1.8); "
          f"peak_rss_mb_per_worker {figures['peak_rss_mb_per_worker']:.0f} (target <= 400)")
    merged = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    merged.update(figures)
    RESULTS.write_text(json.dumps(merged, indent=2, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
