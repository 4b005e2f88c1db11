"""Reports: the summary of a run, as text. Rendering only; no logic of the run."""
from __future__ import annotations

from .executive import RunResult


def format_summary(result: RunResult) -> str:
    lines = [f"goal: {result.goal}",
             f"seed: {result.seed}",
             f"success: {'yes' if result.success else 'no'}",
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


def format_statistics(statistics: dict[str, dict], total_time: float) -> str:
    """The execution statistics of the paper's Figure 8 as a table."""
    lines = [f"{'plan':<12}{'duration':>12}{'count':>8}{'sum':>12}",
             f"{'(run)':<12}{total_time:>10.2f} s"]
    for name, s in statistics.items():
        unit = "°" if s["unit"] == "deg" else " m"
        lines.append(f"{name:<12}{s['duration_s']:>10.2f} s{s['count']:>8}{s['sum']:>10.2f}{unit}")
    return "\n".join(lines)
