"""The command line: ``chores run | query | plan | trials``.

Exit codes: 0 success, 1 the activity failed, 2 bad usage or bad input.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Sequence

from .failures import PlanError

DEFAULT_WORLD = Path(__file__).resolve().parents[2] / "models" / "kitchen.json"


class UsageError(Exception):
    """Bad input from the user: reported with exit code 2."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="chores", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run a goal in the simulator",
                         description="Run a goal given by name (its inputs as --NAME TERM options) "
                                     "or as a term.")
    run.add_argument("goal", help="goal name, e.g. entity_placed_at_location, or a goal term")
    _run_options(run)

    trials = sub.add_parser("trials", help="run a goal over many seeds and report the success rate")
    trials.add_argument("goal")
    trials.add_argument("--seeds", default="0-19", help="a range A-B or a list A,B,C (default 0-19)")
    trials.add_argument("--out", type=Path, help="append one JSON line per trial to this file")
    _run_options(trials, seed=False)

    query = sub.add_parser("query", help="print a Prolog query's solutions as JSON")
    query.add_argument("query", help="a Prolog goal, e.g. 'subclass_of(cup, C)'")
    query.add_argument("--limit", type=int, default=50)

    plan = sub.add_parser("plan", help="show the plan of a goal")
    plan.add_argument("goal", help="a goal name")
    plan.add_argument("--tree", action="store_true", help="print the subgoal hierarchy (Figure 6)")
    plan.add_argument("--depth", type=int, default=12)
    return parser


def _run_options(parser: argparse.ArgumentParser, seed: bool = True) -> None:
    if seed:
        parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--gui", action="store_true", help="show the PyBullet window")
    parser.add_argument("--trace", type=Path, help="write the execution trace as JSON lines")
    parser.add_argument("--faults", default="default",
                        help="fault profile: a JSON file, 'default' (the default) or 'none'")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--world", type=Path, default=DEFAULT_WORLD)
    parser.add_argument("--time-limit", type=float, default=1800.0, help="simulated seconds")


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
    from .bridge import KBError
    try:
        if args.command == "query":
            return _query(args)
        if args.command == "plan":
            return _plan(args)
        from .commands import run_command, trials_command
        inputs = goal_inputs(extra)
        if args.command == "run":
            return run_command(args, inputs)
        return trials_command(args, inputs)
    except (UsageError, PlanError, KBError, ValueError, OSError) as error:
        print(f"chores: error: {error}", file=sys.stderr)
        return 2


def _query(args: argparse.Namespace) -> int:
    from .bridge import KnowledgeBase
    kb = KnowledgeBase()
    answer = kb.once("executive:executive_query(Q, L, S)", {"Q": args.query, "L": args.limit})
    solutions: list[Any] = answer["S"] if answer else []
    print(json.dumps(solutions, indent=2))
    return 0 if solutions else 1


def _plan(args: argparse.Namespace) -> int:
    from .bridge import KnowledgeBase
    kb = KnowledgeBase()
    if not kb.holds("plans:goal_level(N, _)", {"N": args.goal}):
        raise UsageError(f"no plan for a goal named {args.goal!r} (try: chores query 'goal_level(N, L)')")
    if args.tree:
        _print_tree(kb, args.goal, 0, args.depth, [])
    else:
        for row in kb.solutions("plans:plan_slot(N, S, V0), executive:term_text(V0, V)", {"N": args.goal}):
            print(f"{row['S']}: {row['V']}")
    return 0


def _print_tree(kb: Any, goal: str, depth: int, max_depth: int, path: list[str]) -> None:
    print("  " * depth + goal)
    if depth >= max_depth or goal in path:
        return
    for row in kb.solutions("plans:subgoal_of(N, S)", {"N": goal}):
        _print_tree(kb, row["S"], depth + 1, max_depth, path + [goal])
