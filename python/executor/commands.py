"""The commands behind the command line: ``run``, ``trials``, ``report`` and ``plan``.

Each takes the parsed options and returns the exit code: 0 success, 1 the activity (or
a trial) failed, 2 bad input (raised as UsageError, reported by the CLI).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any, Iterable, Iterator

from . import queries
from .usage import UsageError


def user_files(args: argparse.Namespace) -> tuple[Path, ...]:
    """The files of ``--load``, each checked to exist, as absolute paths."""
    for given in args.load:
        if not Path(given).is_file():
            raise UsageError(f"--load {given}: no such file")
    return tuple(Path(given).resolve() for given in args.load)


def run_settings(args: argparse.Namespace) -> Any:
    """The run settings of the options, with the files they name checked."""
    from .runs import RunSettings
    if not args.world.is_file():
        raise UsageError(f"--world {args.world}: no such file")
    if args.faults not in ("default", "none") and not Path(args.faults).is_file():
        raise UsageError(f"--faults {args.faults}: neither 'default', 'none' nor a JSON file")
    return RunSettings(world=args.world, faults=args.faults, time_limit=args.time_limit, gui=args.gui,
                       transform=args.transform, load=user_files(args))


def run_command(args: argparse.Namespace, inputs: dict[str, str]) -> int:
    from .bridge import KnowledgeBase
    from .report import format_summary
    from .runs import goal_text, run_once, transformation_names
    settings = run_settings(args)
    kb = KnowledgeBase(user_files=settings.load)
    goal = goal_text(kb, args.goal, inputs)
    transformation_names(kb, settings.transform)
    result = run_once(kb, settings, goal, args.seed, args.trace)
    if args.json:
        print(json.dumps(result.summary(), sort_keys=True))
    else:
        print(format_summary(result))
    return 0 if result.success else 1


def parse_seeds(text: str) -> list[int]:
    """Seeds from ``A-B`` (both included) or ``A,B,C``; UsageError for anything else."""
    try:
        if "-" in text:
            first, last = (int(t) for t in text.split("-", 1))
            seeds = list(range(first, last + 1))
        else:
            seeds = [int(t) for t in text.split(",")]
    except ValueError:
        raise UsageError(f"--seeds {text!r}: expected A-B or A,B,C with whole numbers A <= B") from None
    if not seeds:
        raise UsageError(f"--seeds {text!r}: no seeds in that range (A-B needs A <= B)")
    if len(set(seeds)) != len(seeds):
        raise UsageError(f"--seeds {text!r}: a seed is listed twice")
    return seeds


def _engine(args: argparse.Namespace, config: Any) -> Any:
    if args.engine == "ray":
        from .ray_engine import RayEngine
        return RayEngine(config, args.jobs, args.address)
    if args.address is not None:
        raise UsageError("--address names a Ray cluster: use it with --engine ray")
    from .pool import LocalPool
    return LocalPool(config, args.jobs or os.cpu_count() or 1)


def _progress(records: Iterable[dict[str, Any]], total: int) -> Iterator[dict[str, Any]]:
    """The records as they come, with a progress bar on a terminal (none otherwise)."""
    from tqdm import tqdm
    from .batch import trial_succeeded
    succeeded = 0
    with tqdm(total=total, unit="trial", desc="trials", file=sys.stderr,
              disable=not sys.stderr.isatty()) as bar:
        for record in records:
            succeeded += trial_succeeded(record)
            bar.set_postfix(succeeded=succeeded, refresh=False)
            bar.update()
            yield record


def trials_command(args: argparse.Namespace, inputs: dict[str, str]) -> int:
    from .batch import latest_per_seed, summarize
    from .bridge import KnowledgeBase
    from .records import TrialsFile
    from .report import format_batch
    from .runs import goal_text, transformation_names
    from .trials import TrialConfig
    if args.resume and args.out is None:
        raise UsageError("--resume reads the trials done from --out FILE: give --out")
    seeds = parse_seeds(args.seeds)
    settings = run_settings(args)
    kb = KnowledgeBase(user_files=settings.load)
    goal = goal_text(kb, args.goal, inputs)
    transformation_names(kb, settings.transform)
    results = TrialsFile(args.out, goal) if args.out is not None else None
    done = results.seeds() if results is not None and args.resume else set()
    todo = [s for s in seeds if s not in done]
    if args.trace_dir is not None:
        args.trace_dir.mkdir(parents=True, exist_ok=True)
    config = TrialConfig(goal=goal, settings=settings, trace_dir=args.trace_dir)
    new: list[dict[str, Any]] = []
    try:
        with _engine(args, config) as engine:
            if results is not None:
                results.open()
            for record in _progress(engine.run(todo), len(todo)):
                if results is not None:
                    results.append(record)
                new.append(record)
    except KeyboardInterrupt:
        where = f"; {args.out} holds them, run again with --resume to go on" if args.out else ""
        print(f"chores: interrupted after {len(new)} of {len(todo)} trials{where}", file=sys.stderr)
        return 1
    finally:
        if results is not None:
            results.close()
    wanted = set(seeds)
    pool = results.records if results is not None else new
    records = [r for r in latest_per_seed(pool) if r["seed"] in wanted]
    summary = summarize(goal, records)
    print(json.dumps(summary.as_dict(), sort_keys=True) if args.json else format_batch(summary))
    return 0 if summary.succeeded == summary.trials else 1


def report_command(args: argparse.Namespace) -> int:
    from .records import TRACE, file_kind, read_lines, trace_events
    records, _ = read_lines(args.file)
    if file_kind(args.file, records) == TRACE:
        return _report_trace(args, trace_events(records))
    return _report_trials(args, records)


def _report_trace(args: argparse.Namespace, events: list[Any]) -> int:
    from .bridge import KnowledgeBase
    from .report import format_statistics
    from .statistics import execution_statistics
    basic_goals = KnowledgeBase().basic_goals    # the rows of Figure 8 are the table's
    stats = {name: s.as_dict() for name, s in execution_statistics(events, basic_goals).items()}
    if args.json:
        print(json.dumps(stats, sort_keys=True))
    else:
        duration = max(e.time for e in events) - min(e.time for e in events)
        print(format_statistics(stats, duration))
    if args.plot is not None:
        from .plots import plot_timeline
        from .timeline import build_timeline
        plot_timeline(build_timeline(events, basic_goals), args.plot)
    return 0


def _report_trials(args: argparse.Namespace, records: list[dict[str, Any]]) -> int:
    from .batch import latest_per_seed, summarize
    from .report import format_batch
    goals = sorted({r["goal"] for r in records})
    if len(goals) > 1:
        raise UsageError(f"{args.file}: holds trials of several goals ({', '.join(goals)}); "
                         "report each goal's file apart")
    trials = latest_per_seed(records)
    summary = summarize(goals[0], trials)
    print(json.dumps(summary.as_dict(), sort_keys=True) if args.json else format_batch(summary))
    if args.plot is not None:
        from .plots import plot_failure_kinds
        plot_failure_kinds(summary.goal, trials, args.plot)
    return 0


def plan_command(args: argparse.Namespace) -> int:
    from .bridge import KnowledgeBase
    from .report import format_plans
    kb = KnowledgeBase(user_files=user_files(args))
    if args.transformed:
        if args.tree or args.format != "text":
            raise UsageError("--transformed prints the plan as it will run: leave out --tree and --format")
        text = _transformed_plan(kb, args.goal, args.transform)
    elif args.tree:
        from .hierarchy import build_hierarchy, indented, to_dot, to_svg
        hierarchy = build_hierarchy(kb, args.goal, args.depth)
        if args.format == "dot":
            text = to_dot(hierarchy)
        elif args.format == "svg":
            text = to_svg(to_dot(hierarchy))
        else:
            text = indented(hierarchy)
    else:
        if args.format != "text":
            raise UsageError("--format dot and svg draw the hierarchy: add --tree")
        plans = kb.once(queries.PLAN_SLOTS, {"G": args.goal})
        if not plans or not plans["P"]:
            raise UsageError(f"no plan for a goal {args.goal!r} (try: chores query 'goal_level(N, L)')")
        text = format_plans(plans["P"])
    if args.out is not None:
        args.out.write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)
    return 0


def _transformed_plan(kb: Any, goal: str, selection: str) -> str:
    """The plan of a goal term as the executive will run it, after the transformations
    that ``selection`` selects, and what each of them replaced."""
    if not kb.holds(queries.GOAL_KNOWN, {"G": goal}):
        raise UsageError(f"--transformed needs a goal term that a plan achieves, got {goal!r}")
    answer = kb.once(queries.PLAN_TRANSFORMED, {"G": goal, "T": selection})
    plan = answer["D"]
    lines = [f"plan of {plan['goal']}, as it will run:", str(plan["plan"]).rstrip(), ""]
    applied = plan["applied"]
    lines.append(f"transformations applied: {len(applied)}" + (":" if applied else ""))
    for entry in applied:
        lines += [f"- {entry['name']}", f"  replaced: {entry['replaced']}", f"  by: {entry['by']}"]
    if plan["designators"]:
        lines += ["", "designators the rewritten plan refers to:"]
        lines += [f"  {d['id']} = {d['description']}" for d in plan["designators"]]
    return "\n".join(lines) + "\n"
