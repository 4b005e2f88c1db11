"""The summary of a batch of trials: the success rate with its 95% confidence interval
(Wilson's score interval), per failure kind how often it was raised, recovered and
ended a trial, and the mean simulated and wall time.

A trial counts as a success only when the robot's plan succeeded and, where the
simulator checked the goal against its ground truth (``verified`` is not null), the
goal really holds. Where the two disagree, the summary counts it both ways.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

Z_95 = 1.959963984540054   # the standard normal's 97.5% quantile


def wilson_interval(successes: int, trials: int, z: float = Z_95) -> tuple[float, float]:
    """Wilson's score interval of a success rate; (0, 1) for no trials."""
    if trials == 0:
        return 0.0, 1.0
    p = successes / trials
    denominator = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def trial_succeeded(record: dict[str, Any]) -> bool:
    """The plan succeeded, and the ground truth agrees where it was checked."""
    return bool(record["success"]) and record.get("verified") is not False


@dataclass(frozen=True)
class KindCount:
    """One failure kind over a batch: failures raised, recovered, trials it ended."""

    kind: str
    raised: int = 0
    recovered: int = 0
    ended: int = 0


@dataclass(frozen=True)
class BatchSummary:
    goal: str
    trials: int
    succeeded: int
    interval: tuple[float, float]
    # plan succeeded but the ground truth says the goal does not hold, and the reverse
    believed_not_verified: int
    verified_not_believed: int
    unchecked: int            # trials without a ground-truth check (verified is null)
    crashed: int
    kinds: tuple[KindCount, ...]
    mean_sim_time_s: float | None
    mean_wall_time_s: float | None

    @property
    def success_rate(self) -> float:
        return self.succeeded / self.trials if self.trials else 0.0

    def as_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["success_rate"] = round(self.success_rate, 4)
        data["interval"] = [round(v, 4) for v in self.interval]
        for key in ("mean_sim_time_s", "mean_wall_time_s"):
            data[key] = None if data[key] is None else round(data[key], 3)
        data["kinds"] = {k.kind: {"raised": k.raised, "recovered": k.recovered, "ended": k.ended}
                         for k in self.kinds}
        return data


def latest_per_seed(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One record per seed, the last one written (a seed run again counts once), in
    the order of the seeds' first records."""
    latest: dict[int, dict[str, Any]] = {}
    for record in records:
        latest[int(record["seed"])] = record
    return list(latest.values())


def _mean(values: list[float]) -> float | None:
    return sum(values) / len(values) if values else None


def summarize(goal: str, records: list[dict[str, Any]]) -> BatchSummary:
    """The summary of the trial records of one goal."""
    raised: dict[str, int] = {}
    recovered: dict[str, int] = {}
    ended: dict[str, int] = {}
    for record in records:
        for kind, counts in record.get("failure_kinds", {}).items():
            raised[kind] = raised.get(kind, 0) + int(counts["raised"])
            recovered[kind] = recovered.get(kind, 0) + int(counts["recovered"])
        if record.get("ended_by") is not None:
            ended[record["ended_by"]] = ended.get(record["ended_by"], 0) + 1
    kinds = tuple(KindCount(k, raised.get(k, 0), recovered.get(k, 0), ended.get(k, 0))
                  for k in sorted(raised.keys() | ended.keys()))
    succeeded = sum(trial_succeeded(r) for r in records)
    return BatchSummary(
        goal=goal, trials=len(records), succeeded=succeeded,
        interval=wilson_interval(succeeded, len(records)),
        believed_not_verified=sum(bool(r["success"]) and r.get("verified") is False for r in records),
        verified_not_believed=sum(not r["success"] and r.get("verified") is True for r in records),
        unchecked=sum(r.get("verified") is None for r in records),
        crashed=sum("error" in r for r in records),
        kinds=kinds,
        mean_sim_time_s=_mean([r["sim_time_s"] for r in records if r.get("sim_time_s") is not None]),
        mean_wall_time_s=_mean([r["wall_time_s"] for r in records if r.get("wall_time_s") is not None]))


def outcome(record: dict[str, Any]) -> str:
    """A trial's outcome, for tables and plots: succeeded, not verified, failed, crashed."""
    if "error" in record:
        return "crashed"
    if trial_succeeded(record):
        return "succeeded"
    return "not verified" if record["success"] else "failed"
