"""``chores run`` and ``chores trials``: build the simulator and the executive, run,
report."""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from .bridge import KnowledgeBase
from .executive import Executive, RunResult
from .report import format_summary
from .trace import Trace

Q_GOAL = "executive:executive_goal(N, I, G)"


def goal_text(kb: KnowledgeBase, goal: str, inputs: dict[str, str]) -> str:
    """The goal term as text: a term given whole, or a name with --NAME TERM inputs."""
    if "(" in goal or not inputs and not kb.holds("plans:plan_slot(N, inputs, [_|_])", {"N": goal}):
        if inputs:
            raise ValueError(f"goal {goal!r} is a term; it takes no --NAME inputs")
        return goal
    answer = kb.once(Q_GOAL, {"N": goal, "I": inputs})
    if answer is None:
        raise ValueError(f"cannot build goal {goal!r} from inputs {inputs}")
    return str(answer["G"])


def make_sim(args: argparse.Namespace, seed: int) -> Any:
    from sim import FaultProfile, Sim
    if args.faults == "none":
        faults = FaultProfile.none()
    elif args.faults == "default":
        faults = FaultProfile.default()
    else:
        faults = FaultProfile.load(Path(args.faults))
    return Sim(world=args.world, seed=seed, gui=args.gui, faults=faults)


def run_once(args: argparse.Namespace, goal: str, seed: int, kb: KnowledgeBase,
             trace_path: Path | None) -> RunResult:
    sim = make_sim(args, seed)
    trace = Trace(trace_path)
    try:
        return Executive(sim, kb, trace).run(goal, seed, time_limit=args.time_limit)
    finally:
        trace.close()
        sim.close()


def run_command(args: argparse.Namespace, inputs: dict[str, str]) -> int:
    kb = KnowledgeBase()
    goal = goal_text(kb, args.goal, inputs)
    result = run_once(args, goal, args.seed, kb, args.trace)
    if args.json:
        print(json.dumps(result.summary(), sort_keys=True))
    else:
        print(format_summary(result))
    return 0 if result.success else 1


def parse_seeds(text: str) -> list[int]:
    try:
        if "-" in text:
            first, last = (int(t) for t in text.split("-", 1))
            seeds = list(range(first, last + 1))
        else:
            seeds = [int(t) for t in text.split(",")]
    except ValueError:
        raise ValueError(f"--seeds {text!r}: expected A-B or A,B,C") from None
    if not seeds:
        raise ValueError(f"--seeds {text!r}: no seeds in that range")
    return seeds


def trials_command(args: argparse.Namespace, inputs: dict[str, str]) -> int:
    kb = KnowledgeBase()
    goal = goal_text(kb, args.goal, inputs)
    seeds = parse_seeds(args.seeds)
    out = open(args.out, "a", encoding="utf-8") if args.out else None
    results: list[RunResult] = []
    try:
        for i, seed in enumerate(seeds):
            result = run_once(args, goal, seed, kb, None)
            results.append(result)
            if out is not None:
                out.write(json.dumps(result.summary(), sort_keys=True) + "\n")
                out.flush()
            if sys.stderr.isatty():
                print(f"\r{i + 1}/{len(seeds)} trials", end="", file=sys.stderr)
        if sys.stderr.isatty():
            print(file=sys.stderr)
    finally:
        if out is not None:
            out.close()
    succeeded = sum(r.success for r in results)
    injected = sum(len(r.injected_faults) for r in results)
    failures = [f for r in results for f in r.failures]
    recovered = sum(f["recovered"] for f in failures)
    summary = {"goal": goal, "trials": len(results), "succeeded": succeeded,
               "success_rate": round(succeeded / len(results), 3) if results else 0.0,
               "injected_faults": injected, "failures": len(failures), "recovered": recovered,
               "faults": args.faults}
    print(json.dumps(summary, sort_keys=True) if args.json else
          f"{goal}: {succeeded}/{len(results)} trials succeeded "
          f"({summary['success_rate']:.0%}); {injected} faults injected, "
          f"{len(failures)} failures, {recovered} recovered (faults: {args.faults})")
    return 0 if succeeded == len(results) else 1
