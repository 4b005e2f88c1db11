"""Pictures of runs and trials, drawn with matplotlib's Agg backend (no display needed).
Rendering only: the figures come from ``timeline`` and ``batch``."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from .batch import outcome  # noqa: E402
from .timeline import Row, Timeline  # noqa: E402

STATUS_COLOURS = {"succeeded": "#4c78a8", "failed": "#e45756", "evaporated": "#bab0ac",
                  "running": "#9ecae9"}
CLASS_COLOURS = {"navigation": "#54a24b", "turning": "#eeca3b", "left arm": "#f58518",
                 "right arm": "#b279a2"}
OUTCOME_COLOURS = {"succeeded": "#4c78a8", "failed": "#e45756", "not verified": "#f58518",
                   "crashed": "#79706e"}
LABEL_CHARS = 48


def _short(text: str) -> str:
    return text if len(text) <= LABEL_CHARS else text[:LABEL_CHARS - 1] + "…"


def plot_timeline(timeline: Timeline, path: Path) -> None:
    """The run as rows of bars over simulated time: failures on top, then the goal and
    its steps, then the four plan classes of Figure 8."""
    rows: list[tuple[Row, str | None]] = [(r, None) for r in timeline.steps]
    rows += [(r, CLASS_COLOURS[r.name]) for r in timeline.classes]
    height = 1.2 + 0.28 * (len(rows) + 1)
    fig, ax = plt.subplots(figsize=(12, height))
    top = len(rows)
    for index, (row, colour) in enumerate(rows):
        y = top - 1 - index
        spans = [(b.start, max(b.end - b.start, 1e-3)) for b in row.bars]
        colours = [colour or STATUS_COLOURS.get(b.status, "#cccccc") for b in row.bars]
        ax.broken_barh(spans, (y - 0.35, 0.7), facecolors=colours, edgecolor="none")
    ax.axhline(len(timeline.classes) - 0.5, color="#888888", linewidth=0.6)
    for mark in timeline.failures:
        ax.axvline(mark.time, color="#e45756" if not mark.recovered else "#f58518",
                   linewidth=0.5, alpha=0.35)
        ax.plot(mark.time, top + 0.15, marker="x", markersize=7, linestyle="none",
                color="#f58518" if mark.recovered else "#e45756")
    for time in timeline.recoveries:
        ax.plot(time, top - 0.2, marker="^", markersize=5, linestyle="none", color="#54a24b")
    labels = ["failures"] + [_short(r.name) for r, _ in rows]
    ax.set_yticks(list(range(top, -1, -1)), labels, fontsize=8)
    ax.set_ylim(-0.7, top + 0.7)
    ax.set_xlim(timeline.start, max(timeline.end, timeline.start + 1e-3))
    ax.set_xlabel("simulated time (s)")
    ax.set_title(f"execution trace of {_short(timeline.goal)}", fontsize=10)
    ax.grid(axis="x", color="#eeeeee")
    ax.set_axisbelow(True)
    fig.legend(handles=[Patch(color=STATUS_COLOURS["succeeded"], label="step succeeded"),
                       Patch(color=STATUS_COLOURS["failed"], label="step failed"),
                       Line2D([], [], marker="x", color="#e45756", linestyle="none", label="failure"),
                       Line2D([], [], marker="x", color="#f58518", linestyle="none", label="failure, recovered"),
                       Line2D([], [], marker="^", color="#54a24b", linestyle="none", label="recovery")],
               loc="lower center", ncol=5, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.35 / height, 1, 1))
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_failure_kinds(goal: str, records: list[dict[str, Any]], path: Path) -> None:
    """Failures raised per kind, by the outcome of the trial they arose in; beside it,
    what ended the trials that did not succeed."""
    outcomes = [o for o in OUTCOME_COLOURS if any(outcome(r) == o for r in records)]
    raised: dict[str, dict[str, int]] = {}
    ended: dict[str, int] = {}
    for record in records:
        for kind, counts in record.get("failure_kinds", {}).items():
            per = raised.setdefault(kind, {})
            per[outcome(record)] = per.get(outcome(record), 0) + int(counts["raised"])
        if record.get("ended_by") is not None:
            ended[record["ended_by"]] = ended.get(record["ended_by"], 0) + 1
    kinds = sorted(raised)
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [3, 1.4]})
    width = 0.8 / max(len(outcomes), 1)
    for i, name in enumerate(outcomes):
        xs = [k + (i - (len(outcomes) - 1) / 2) * width for k in range(len(kinds))]
        left.bar(xs, [raised[kind].get(name, 0) for kind in kinds], width,
                 color=OUTCOME_COLOURS[name], label=f"in trials {name}")
    left.set_xticks(range(len(kinds)), [k.replace("_", " ") for k in kinds], rotation=25, ha="right", fontsize=8)
    left.set_ylabel("failures raised")
    left.set_title(f"failure kinds per trial outcome: {len(records)} trials of {_short(goal)}", fontsize=10)
    if kinds:
        left.legend(fontsize=8, frameon=False)
    else:
        left.text(0.5, 0.5, "no failures raised", ha="center", va="center", transform=left.transAxes)
    names = sorted(ended, key=lambda k: -ended[k])
    right.barh(range(len(names)), [ended[n] for n in names], height=0.6, color="#e45756")
    right.set_yticks(range(len(names)), [n.replace("_", " ") for n in names], fontsize=8)
    right.set_ylim(max(len(names), 4) - 0.5, -0.5)   # the most frequent on top, bars kept slim
    right.set_xlabel("trials")
    right.set_title("what ended the failed trials", fontsize=10)
    if not names:
        right.text(0.5, 0.5, "none failed", ha="center", va="center", transform=right.transAxes)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
