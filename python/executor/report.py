"""Reports as text: a run's summary, the execution statistics of Figure 8, a batch of
trials, the plans of a goal. Rendering only; the figures come from elsewhere."""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .batch import BatchSummary

if TYPE_CHECKING:   # a report of files needs no knowledge base loaded
    from .executive import RunResult

VERDICT = {True: "yes", False: "no", None: "not checked"}


def format_summary(result: RunResult) -> str:
    lines = [f"goal: {result.goal}",
             f"seed: {result.seed}",
             f"success: {'yes' if result.success else 'no'}",
             f"goal holds in the simulator: {VERDICT[result.verified]}"
             + "".join(f"\n  {problem}" for problem in result.verified_problems),
             f"simulated time: {result.sim_time_s:.1f} s (wall {result.wall_time_s:.1f} s)"]
    if result.failure:
        lines.append(f"failed with: {result.failure['kind']} in {result.failure['goal']}")
    lines.append(f"failures: {len(result.failures)} "
                 f"({sum(f['recovered'] for f in result.failures)} recovered)")
    for f in result.failures:
        lines.append(f"  {f['time']:8.2f} s  {f['kind']:<22} {'recovered' if f['recovered'] else 'not recovered'}"
                     f"  in {f['goal']}")
    lines.append(f"injected faults: {len(result.injected_faults)}")
    for f in result.injected_faults:
        lines.append(f"  {f['time']:8.2f} s  {f['kind']}")
    lines.append("")
    lines.append(format_statistics(result.statistics, result.sim_time_s))
    return "\n".join(lines)


def format_statistics(statistics: dict[str, dict[str, Any]], total_time: float) -> str:
    """The execution statistics of the paper's Figure 8 as a table."""
    lines = [f"{'plan':<12}{'duration':>12}{'count':>8}{'sum':>12}",
             f"{'(run)':<12}{total_time:>10.2f} s"]
    for name, s in statistics.items():
        unit = "°" if s["unit"] == "deg" else " m"
        lines.append(f"{name:<12}{s['duration_s']:>10.2f} s{s['count']:>8}{s['sum']:>10.2f}{unit}")
    return "\n".join(lines)


def _seconds(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f} s"


def format_batch(summary: BatchSummary) -> str:
    """A batch of trials: success rate and interval, failures per kind, mean times."""
    low, high = summary.interval
    lines = [f"{summary.goal}: {summary.succeeded}/{summary.trials} trials succeeded "
             f"({summary.success_rate:.0%}, 95% CI {low:.0%}-{high:.0%})"]
    checked = summary.trials - summary.unchecked
    if checked:
        lines.append(f"ground truth checked in {checked} trials: {summary.believed_not_verified} "
                     f"believed done but not so, {summary.verified_not_believed} done but not believed")
    else:
        lines.append("ground truth: not checked for this goal (success is the plan's own verdict)")
    if summary.crashed:
        lines.append(f"crashed: {summary.crashed} trials (recorded with their error)")
    lines.append(f"mean simulated time {_seconds(summary.mean_sim_time_s)}, "
                 f"mean wall time {_seconds(summary.mean_wall_time_s)}")
    if summary.kinds:
        lines.append("")
        lines.append(f"{'failure kind':<24}{'raised':>8}{'recovered':>11}{'ended a trial':>15}")
        for k in summary.kinds:
            lines.append(f"{k.kind:<24}{k.raised:>8}{k.recovered:>11}{k.ended:>15}")
    return "\n".join(lines)


SLOTS = (("level", "level"), ("description", "description"), ("inputs", "inputs"),
         ("heuristics", "heuristics"), ("prepare", "prepare"), ("subgoals", "subgoals"),
         ("cleanup", "clean-up"), ("monitor", "monitor"), ("recover", "recover"))


def format_plans(plans: list[dict[str, Any]]) -> str:
    """The plans of a goal, slot by slot in the order of Figure 3, one after the other."""
    blocks = []
    for number, plan in enumerate(plans, start=1):
        lines = [f"plan {number} of {len(plans)}: {plan['goal']}"]
        for key, title in SLOTS:
            value = str(plan[key])
            if key == "subgoals" or "\n" in value:
                lines.append(f"  {title}:")
                lines.extend(f"      {line}" for line in value.splitlines())
            else:
                lines.append(f"  {title + ':':<13}{value if value not in ('', '[]') else '-'}")
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks) + "\n"
