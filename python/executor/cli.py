"""The command line: ``chores run | trials | report | query | plan``.

Exit codes: 0 success, 1 the activity failed, 2 bad usage or bad input.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Sequence

from .failures import PlanError
from .usage import UsageError

DEFAULT_WORLD = Path(__file__).resolve().parents[2] / "models" / "kitchen.json"


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="chores", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run a goal in the simulator",
                         description="Run a goal given by name (its inputs as --NAME TERM options) "
                                     "or as a term.")
    run.add_argument("goal", help="goal name, e.g. entity_placed_at_location, or a goal term")
    _run_options(run)
    run.add_argument("--trace", type=Path, help="write the execution trace as JSON lines")

    trials = sub.add_parser("trials", help="run a goal over many seeds, in parallel, and summarize",
                            description="Run a goal once per seed in worker processes (each its own "
                                        "SWI-Prolog and PyBullet) and print the success rate with its "
                                        "95% confidence interval and the failures per kind.")
    trials.add_argument("goal")
    trials.add_argument("--seeds", default="0-19", help="a range A-B or a list A,B,C (default 0-19)")
    trials.add_argument("--jobs", type=positive_int,
                        help="worker processes (default: the number of cores; on a Ray cluster, its CPUs)")
    trials.add_argument("--out", type=Path, help="append one JSON line per finished trial to this file")
    trials.add_argument("--resume", action="store_true",
                        help="run only the seeds that --out does not hold yet")
    trials.add_argument("--engine", choices=("local", "ray"), default="local",
                        help="local: a pool of processes here (default); ray: Ray actors")
    trials.add_argument("--address", help="a running Ray cluster, HOST:PORT (default: a local Ray)")
    trials.add_argument("--trace-dir", type=Path, help="write each trial's trace to DIR/seed-S.jsonl")
    _run_options(trials, seed=False)

    report = sub.add_parser("report", help="the statistics of a trace, or the summary of trials",
                            description="For a trace (chores run --trace): the execution statistics "
                                        "of Figure 8; for trials (chores trials --out): their summary.")
    report.add_argument("file", type=Path)
    report.add_argument("--json", action="store_true", help="print one JSON object")
    report.add_argument("--plot", type=Path, metavar="PNG",
                        help="draw the trace as a timeline, or the trials' failure kinds per outcome")

    query = sub.add_parser("query", help="print a Prolog query's solutions as JSON")
    query.add_argument("query", help="a Prolog goal, e.g. 'subclass_of(cup, C)'")
    query.add_argument("--limit", type=positive_int, default=50)
    _load_option(query)

    plan = sub.add_parser("plan", help="show the plans of a goal, or its subgoal hierarchy",
                          description="Print the slots of each plan of a goal (a name or a term), or "
                                      "with --tree the subgoal hierarchy of Figure 6.")
    plan.add_argument("goal", help="a goal name or term")
    plan.add_argument("--tree", action="store_true", help="the subgoal hierarchy (Figure 6)")
    plan.add_argument("--format", choices=("text", "dot", "svg"), default="text",
                      help="the hierarchy as indented text, Graphviz DOT or SVG (drawn by Graphviz)")
    plan.add_argument("--depth", type=positive_int, default=12)
    plan.add_argument("--transformed", action="store_true",
                      help="the plan of a goal term as it will run, after the transformations")
    plan.add_argument("--transform", default="default", metavar="NAME,...|default|none",
                      help="with --transformed: the transformation rules (default: the default set)")
    plan.add_argument("--out", type=Path, help="write to this file instead of standard output")
    _load_option(plan)
    return parser


def _load_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--load", type=Path, action="append", default=[], metavar="FILE.pl",
                        help="consult a file of your own plans, heuristics, classes and recovery "
                             "into the knowledge base first (repeatable)")


def _run_options(parser: argparse.ArgumentParser, seed: bool = True) -> None:
    if seed:
        parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--gui", action="store_true", help="show the PyBullet window")
    parser.add_argument("--faults", default="default",
                        help="fault profile: a JSON file, 'default' (the default) or 'none'")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--world", type=Path, default=DEFAULT_WORLD)
    parser.add_argument("--time-limit", type=float, default=1800.0, help="simulated seconds")
    parser.add_argument("--transform", default="default", metavar="NAME,...|default|none",
                        help="plan transformation rules to apply: names separated by commas, "
                             "'default' (the default set, the default) or 'none'")
    _load_option(parser)


def goal_inputs(extra: list[str]) -> dict[str, str]:
    """``--entity TERM --location TERM`` pairs after the goal name, as a dict."""
    inputs: dict[str, str] = {}
    items = list(extra)
    while items:
        key = items.pop(0)
        if not key.startswith("--") or not items:
            raise UsageError(f"expected '--NAME TERM' goal inputs, got {key!r}")
        inputs[key[2:].replace("-", "_")] = items.pop(0)
    return inputs


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra and args.command not in ("run", "trials"):
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    from . import commands
    errors: tuple[type[Exception], ...] = (UsageError, PlanError, ValueError, OSError)
    if args.command != "report":   # a report reads files, and at most the project's own tables
        from .bridge import KBError
        errors += (KBError,)
    try:
        if args.command == "query":
            return _query(args)
        if args.command == "plan":
            return commands.plan_command(args)
        if args.command == "report":
            return commands.report_command(args)
        inputs = goal_inputs(extra)
        if args.command == "run":
            return commands.run_command(args, inputs)
        return commands.trials_command(args, inputs)
    except errors as error:
        print(f"chores: error: {error}", file=sys.stderr)
        return 2


def _query(args: argparse.Namespace) -> int:
    from . import queries
    from .bridge import KnowledgeBase
    from .commands import user_files
    kb = KnowledgeBase(user_files=user_files(args))
    answer = kb.once(queries.QUERY, {"Q": args.query, "L": args.limit})
    solutions: list[Any] = answer["S"] if answer else []
    print(json.dumps(solutions, indent=2))
    return 0 if solutions else 1
