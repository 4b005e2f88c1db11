"""The paper's evaluation, reproduced (``make evaluate``): trials of set_the_table under the
default faults, a traced boil_pasta, the subgoal hierarchy; writes docs/evaluation.md
with our figures beside the paper's, and the pictures under docs/evaluation/. On request
also trials of boil_pasta (``--pasta-trials``) and, for groups of persons, the same seeds
with the default plan transformations and without (``--transform-persons``).

The raw data (trials, traces) goes to build/evaluation/. Every step is a ``chores``
command, printed as it runs and written into the document, so any figure can be made
again by hand.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import shlex
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

DOC = ROOT / "docs" / "evaluation.md"
PICTURES = ROOT / "docs" / "evaluation"
DATA = ROOT / "build" / "evaluation"

PAPER_SUCCESS = 0.86
# The paper's Figure 8 (boil_pasta): its table lists five durations for the plan and its
# four classes of basic plans, and counts and sums for the four classes.
PAPER_FIGURE_8 = {"(run)": (1138.10, None, None),
                  "navigation": (195.75, 17, "21.96 m"), "turning": (52.21, 15, "820.55°"),
                  "left arm": (145.39, 79, "17.44 m"), "right arm": (191.41, 99, "23.29 m")}
PAPER_LEVELS = "7-9"


def chores(*args: str, ok: tuple[int, ...] = (0,)) -> tuple[subprocess.CompletedProcess, float, str]:
    """Run a chores command; its result, its wall time and its command line."""
    line = "chores " + " ".join(shlex.quote(a) for a in args)
    print(f"$ {line}", flush=True)
    started = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "executor", *args], cwd=ROOT, text=True,
                          stdout=subprocess.PIPE)
    seconds = time.perf_counter() - started
    if proc.returncode not in ok:
        raise SystemExit(f"evaluate: `{line}` exited {proc.returncode}")
    return proc, seconds, line


def last_json(proc: subprocess.CompletedProcess) -> Any:
    """The JSON object a command printed (its last line that is one)."""
    for line in reversed(proc.stdout.splitlines()):
        if line.startswith("{"):
            return json.loads(line)
    raise SystemExit("evaluate: a command printed no JSON object")


def minutes(seconds: float) -> str:
    return f"{int(seconds // 60)} min {int(seconds % 60):02d} s"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0-49")
    parser.add_argument("--persons", default="alice,bob")
    parser.add_argument("--jobs", default=str(os.cpu_count() or 1))
    parser.add_argument("--pasta-seed", default="1")
    parser.add_argument("--pasta-faults", default="none")
    parser.add_argument("--pasta-trials", default="", help="seeds of boil_pasta trials (none if empty)")
    parser.add_argument("--transform-persons", default="",
                        help="groups of persons, ';' between groups, ',' within one: each group's "
                             "table set with the default transformations and without (none if empty)")
    parser.add_argument("--transform-seeds", default="0-19")
    parser.add_argument("--resume", action="store_true", help="keep the trials of an earlier run")
    args = parser.parse_args(argv)
    persons = [p.strip() for p in args.persons.split(",") if p.strip()]
    goal = f"set_the_table([{', '.join(persons)}])"
    PICTURES.mkdir(parents=True, exist_ok=True)
    DATA.mkdir(parents=True, exist_ok=True)
    trials_file = DATA / "set_the_table.jsonl"
    if not args.resume:
        trials_file.unlink(missing_ok=True)
    started = time.perf_counter()
    steps: list[tuple[str, float]] = []

    proc, seconds, line = chores("trials", goal, "--seeds", args.seeds, "--jobs", args.jobs,
                                 "--out", str(trials_file.relative_to(ROOT)), "--resume",
                                 "--trace-dir", str((DATA / "traces").relative_to(ROOT)), "--json",
                                 ok=(0, 1))
    steps.append((line, seconds))
    trials = last_json(proc)
    proc, seconds, line = chores("report", str(trials_file.relative_to(ROOT)),
                                 "--plot", "docs/evaluation/failure_kinds.png")
    steps.append((line, seconds))
    records = [json.loads(x) for x in trials_file.read_text().splitlines() if x.strip()]
    shown = min(records, key=lambda r: r["seed"])
    trial_trace = DATA / "traces" / f"seed-{shown['seed']}.jsonl"
    proc, seconds, line = chores("report", str(trial_trace.relative_to(ROOT)),
                                 "--plot", "docs/evaluation/set_the_table_timeline.png")
    steps.append((line, seconds))

    pasta_trace = DATA / "boil_pasta.jsonl"
    proc, seconds, line = chores("run", "boil_pasta", "--seed", args.pasta_seed, "--faults", args.pasta_faults,
                                 "--trace", str(pasta_trace.relative_to(ROOT)), "--json", ok=(0, 1))
    steps.append((line, seconds))
    pasta = last_json(proc)
    proc, seconds, line = chores("report", str(pasta_trace.relative_to(ROOT)),
                                 "--plot", "docs/evaluation/boil_pasta_timeline.png")
    steps.append((line, seconds))

    pasta_trials = None
    if args.pasta_trials:
        pasta_file = DATA / "boil_pasta_trials.jsonl"
        if not args.resume:
            pasta_file.unlink(missing_ok=True)
        proc, seconds, line = chores("trials", "boil_pasta", "--seeds", args.pasta_trials, "--jobs", args.jobs,
                                     "--out", str(pasta_file.relative_to(ROOT)), "--resume", "--json", ok=(0, 1))
        steps.append((line, seconds))
        pasta_trials = last_json(proc)

    comparisons = []
    for group in [g for g in args.transform_persons.split(";") if g.strip()]:
        names = [p.strip() for p in group.split(",") if p.strip()]
        group_goal = f"set_the_table([{', '.join(names)}])"
        pair = {}
        for rules in ("default", "none"):
            out_file = DATA / f"transform_{'_'.join(names)}_{rules}.jsonl"
            if not args.resume:
                out_file.unlink(missing_ok=True)
            if rules == "default" and names == persons:
                reuse(records, args.transform_seeds, out_file)
            proc, seconds, line = chores("trials", group_goal, "--seeds", args.transform_seeds,
                                         "--transform", rules, "--jobs", args.jobs,
                                         "--out", str(out_file.relative_to(ROOT)), "--resume", "--json",
                                         ok=(0, 1))
            steps.append((line, seconds))
            pair[rules] = last_json(proc)
        comparisons.append((group_goal, pair))

    proc, seconds, line = chores("plan", "set_the_table", "--tree", "--format", "svg",
                                 "--out", "docs/evaluation/set_the_table_hierarchy.svg")
    steps.append((line, seconds))
    from executor.bridge import KnowledgeBase
    from executor.hierarchy import build_hierarchy
    kb = KnowledgeBase()
    levels = {name: build_hierarchy(kb, name).depth() for name in ("set_the_table", "boil_pasta")}

    DOC.write_text(document(args, goal, trials, shown, pasta, levels, steps,
                            time.perf_counter() - started, pasta_trials, comparisons), encoding="utf-8")
    print(f"wrote {DOC.relative_to(ROOT)}")
    return 0


def reuse(records: list[dict[str, Any]], seeds: str, out_file: Path) -> None:
    """Start ``out_file`` with the trials of ``records`` whose seeds ``seeds`` names and
    it lacks: the same goal, seed and settings give the same trial (a trial is
    reproducible from its seed), so ``--resume`` then runs only the others."""
    from executor.commands import parse_seeds
    wanted = set(parse_seeds(seeds))
    have = set()
    if out_file.exists():
        have = {json.loads(x)["seed"] for x in out_file.read_text().splitlines() if x.strip()}
    with out_file.open("a", encoding="utf-8") as out:
        for record in records:
            if record["seed"] in wanted and record["seed"] not in have:
                out.write(json.dumps(record, sort_keys=True) + "\n")


def revision() -> str:
    """`` at commit X`` for the tree the figures were made on (`` at commit X with changes``
    when it differs from X), or nothing outside a git checkout."""
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, text=True,
                              capture_output=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", "prolog", "python",
                                "models"], cwd=ROOT, text=True, capture_output=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""
    return f" at commit {head}" + (" with changes" if dirty else "")


def document(args: argparse.Namespace, goal: str, trials: dict[str, Any], shown: dict[str, Any],
             pasta: dict[str, Any], levels: dict[str, int], steps: list[tuple[str, float]],
             total: float, pasta_trials: dict[str, Any] | None = None,
             comparisons: list[tuple[str, dict[str, dict[str, Any]]]] = ()) -> str:
    low, high = trials["interval"]
    make = (f"make evaluate EVAL_SEEDS={args.seeds} EVAL_PERSONS={args.persons} EVAL_JOBS={args.jobs} "
            f"EVAL_PASTA_SEED={args.pasta_seed} EVAL_PASTA_FAULTS={args.pasta_faults}"
            + (f" EVAL_PASTA_TRIALS={args.pasta_trials}" if args.pasta_trials else "")
            + (f" EVAL_TRANSFORM_PERSONS='{args.transform_persons}' EVAL_TRANSFORM_SEEDS={args.transform_seeds}"
               if args.transform_persons else "")
            + (" EVAL_RESUME=1" if args.resume else ""))
    kept = ([f"The trials were kept from an earlier run of the same `chores trials` command "
             f"(`--resume`), which ran only the seeds missing from "
             f"`{(DATA / 'set_the_table.jsonl').relative_to(ROOT)}`: the wall time per trial is "
             f"in the table below, not in the command's line above.", ""] if args.resume else [])
    out = [
        "# Evaluation: the paper's figures, reproduced",
        "",
        f"Made by `{make}` on {datetime.date.today().isoformat()}{revision()}, on {os.cpu_count()} "
        f"cores, in {minutes(total)} of wall time. The commands it ran, and how long each took:",
        "",
        "| command | wall time |", "|---|---|",
        *[f"| `{line}` | {minutes(seconds)} |" for line, seconds in steps],
        "",
        *kept,
        "## Success rate of setting the table",
        "",
        f"`{goal}`, {trials['trials']} seeded trials under the default fault profile "
        "(`models/faults/default.json`: its rates are explained in `python/sim/README.md`). "
        "A trial counts as a success only when the plan succeeded and, where the simulator "
        "checks the goal against its ground truth, the goal holds.",
        "",
        "| | paper | chores |", "|---|---|---|",
        f"| success rate | {PAPER_SUCCESS:.0%} (with recovery; trials and fault rates not given) | "
        f"{trials['succeeded']}/{trials['trials']} = {trials['success_rate']:.0%} "
        f"(95% CI {low:.0%}-{high:.0%}, Wilson) |",
        f"| ground truth checked | - | {trials['trials'] - trials['unchecked']} trials: "
        f"{trials['believed_not_verified']} believed done but not so, "
        f"{trials['verified_not_believed']} done but not believed |",
        f"| mean simulated time | - | {trials['mean_sim_time_s'] or 0:.0f} s |",
        f"| mean wall time | - | {trials['mean_wall_time_s'] or 0:.0f} s |",
        "",
        "Failures per kind over all trials (raised: each failure once; recovered: a plan on its "
        "way up went on and succeeded; ended a trial: the kind the trial failed with, "
        "`time_limit` when the simulated clock ran out, `error` when the trial crashed):",
        "",
        "| failure kind | raised | recovered | ended a trial |", "|---|---:|---:|---:|",
        *[f"| {kind} | {c['raised']} | {c['recovered']} | {c['ended']} |"
          for kind, c in sorted(trials["kinds"].items())],
        "",
        "![failure kinds per trial outcome](evaluation/failure_kinds.png)",
        "",
        f"The trace of seed {shown['seed']} ({'succeeded' if shown['success'] else 'failed'}"
        f"{', ended by ' + str(shown['ended_by']) if shown.get('ended_by') else ''}):",
        "",
        "![a table setting's execution trace](evaluation/set_the_table_timeline.png)",
        "",
        "## Figure 8: execution statistics of boiling pasta",
        "",
        f"`chores run boil_pasta --seed {args.pasta_seed} --faults {args.pasta_faults}`: "
        f"{'succeeded' if pasta['success'] else 'failed'}, {pasta['sim_time_s']:.0f} s simulated.",
        "",
        "| plan | paper: duration | count | sum | chores: duration | count | sum |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for name, (duration, count, total_sum) in PAPER_FIGURE_8.items():
        if name == "(run)":
            ours = (f"{pasta['sim_time_s']:.2f} s", "", "")
        else:
            s = pasta["statistics"][name]
            unit = "°" if s["unit"] == "deg" else " m"
            ours = (f"{s['duration_s']:.2f} s", str(s["count"]), f"{s['sum']:.2f}{unit}")
        out.append(f"| {name} | {duration:.2f} s | {count if count is not None else ''} | "
                   f"{total_sum or ''} | {ours[0]} | {ours[1]} | {ours[2]} |")
    odometry = pasta.get("odometry", {})
    out += [
        "",
        "The paper's table lists five durations: the first (1138.10 s) is the whole plan's, "
        "the other four its classes' in the order of the rows. Turning counts the base's "
        "rotation on the spot (translation below 5 mm/s), whether a `base_turn` or the turn "
        "at the end of a `base_navigate`; our base is holonomic and mostly turns while it "
        f"drives. By the robot's odometry the base drove {odometry.get('base_m', 0):.2f} m "
        f"and turned {odometry.get('rotation_deg', 0):.0f}° in all, "
        f"{odometry.get('turn_deg', 0):.0f}° of it on the spot.",
        "",
        "![boil_pasta's execution trace](evaluation/boil_pasta_timeline.png)",
        "",
        *pasta_trials_section(pasta_trials),
        *transform_section(comparisons, args.transform_seeds),
        "## Figure 6: the subgoal hierarchy",
        "",
        "| | paper | chores |", "|---|---|---|",
        f"| levels below set_the_table | {PAPER_LEVELS} | {levels['set_the_table']} |",
        f"| levels below boil_pasta | {PAPER_LEVELS} | {levels['boil_pasta']} |",
        "",
        "Levels count the goals on the longest path from the activity down to a basic goal "
        "of the robot interface, both included, without a goal repeated.",
        "",
        "![the subgoal hierarchy of set_the_table](evaluation/set_the_table_hierarchy.svg)",
        "",
    ]
    return "\n".join(out)


def rate(summary: dict[str, Any]) -> str:
    low, high = summary["interval"]
    return (f"{summary['succeeded']}/{summary['trials']} = {summary['success_rate']:.0%} "
            f"(95% CI {low:.0%}-{high:.0%})")


def pasta_trials_section(summary: dict[str, Any] | None) -> list[str]:
    if summary is None:
        return []
    ended = ", ".join(f"{kind} {c['ended']}" for kind, c in sorted(summary["kinds"].items()) if c["ended"])
    return ["## Boiling pasta under the default faults", "",
            f"`boil_pasta`, {summary['trials']} seeded trials under the default fault profile: "
            f"{rate(summary)} succeeded (the ground truth checked: the cooked pasta in the "
            f"colander, the hot plate off, no hand holding anything), mean "
            f"{summary['mean_sim_time_s'] or 0:.0f} s simulated. Kinds that ended a trial: "
            f"{ended or 'none'}.", ""]


def transform_section(comparisons: list[tuple[str, dict[str, dict[str, Any]]]], seeds: str) -> list[str]:
    if not comparisons:
        return []
    out = ["## Plan transformations: the same seeds with and without", "",
           f"Each goal over seeds {seeds} under the default faults, once with the default "
           "transformation rules (`--transform default`: both hands, container left open, "
           "reordered items; `docs/transformations.md`) and once without (`--transform none`). "
           "Trials of the first batch's goal and seeds are reused from it (a trial is "
           "reproducible from its seed).", "",
           "| goal | success, transformed | success, untransformed | mean simulated time, "
           "transformed | untransformed | ratio |", "|---|---|---|---:|---:|---:|"]
    for goal, pair in comparisons:
        with_t, without = pair["default"], pair["none"]
        a, b = with_t["mean_sim_time_s"] or 0.0, without["mean_sim_time_s"] or 0.0
        ratio = f"{a / b:.2f}" if b else "-"
        out.append(f"| `{goal}` | {rate(with_t)} | {rate(without)} | {a:.0f} s | {b:.0f} s | {ratio} |")
    out += ["", "The mean simulated time is over all trials of a batch, failed ones included "
            "(a failed trial ends early).", ""]
    return out


if __name__ == "__main__":
    raise SystemExit(main())
