"""One run of a goal in a fresh simulator: what ``chores run`` does, and what every trial
of ``chores trials`` does in its worker, so that a seed gives the same result either way.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from . import queries
from .bridge import KnowledgeBase
from .executive import Executive, RunResult
from .trace import Trace



@dataclass(frozen=True)
class RunSettings:
    """Everything but the goal and the seed that decides a run's outcome."""

    world: Path
    faults: str = "default"       # a fault profile: a JSON file, 'default' or 'none'
    time_limit: float = 1800.0    # simulated seconds
    gui: bool = False
    transform: str = "default"    # transformation rules: 'default', 'none' or NAME,NAME...
    load: tuple[Path, ...] = ()   # a user's files of plans, heuristics, classes (--load)


def transformation_names(kb: KnowledgeBase, selection: str) -> list[str]:
    """The transformation rules ``selection`` names, in the order they apply.

    Raises KBError naming an unknown rule and listing the known ones."""
    return [str(n) for n in kb.once(queries.TRANSFORMATION_NAMES, {"T": selection})["N"]]


def goal_text(kb: KnowledgeBase, goal: str, inputs: dict[str, str]) -> str:
    """The goal term as text: a term given whole, or a name with --NAME TERM inputs.

    Raises ValueError for a goal that no plan of the library achieves."""
    if "(" in goal or not inputs and not kb.holds(queries.HAS_INPUTS, {"N": goal}):
        if inputs:
            raise ValueError(f"goal {goal!r} is a term; it takes no --NAME inputs")
        text = goal
    else:
        answer = kb.once(queries.GOAL, {"N": goal, "I": inputs})
        if answer is None:
            raise ValueError(f"cannot build goal {goal!r} from inputs {inputs}")
        text = str(answer["G"])
    if not kb.holds(queries.GOAL_KNOWN, {"G": text}):
        raise ValueError(f"no plan achieves {text!r} (try: chores query 'goal_level(N, L)')")
    kb.once(queries.GOAL_CHECK, {"G": text})    # arguments that do not fit the plan's inputs raise
    return text


def make_sim(settings: RunSettings, seed: int) -> Any:
    from sim import FaultProfile, Sim
    if settings.faults == "none":
        faults = FaultProfile.none()
    elif settings.faults == "default":
        faults = FaultProfile.default()
    else:
        faults = FaultProfile.load(Path(settings.faults))
    return Sim(world=settings.world, seed=seed, gui=settings.gui, faults=faults)


def ground_truth(sim: Any, goal: str) -> tuple[bool | None, list[str]]:
    """The simulator's own check that the goal holds after the run, with what it found
    wrong; None (and no problems) where the simulator has no check for it."""
    from sim.verification import goal_verdict
    verdict = goal_verdict(sim, goal)
    return (None, []) if verdict is None else (verdict.holds, list(verdict.problems))


def run_once(kb: KnowledgeBase, settings: RunSettings, goal: str, seed: int,
             trace_path: Path | None = None) -> RunResult:
    """Run ``goal`` (a goal term as text) in a new simulator seeded with ``seed``."""
    sim = make_sim(settings, seed)
    trace = Trace(trace_path)
    try:
        result = Executive(sim, kb, trace).run(goal, seed, time_limit=settings.time_limit,
                                               transform=settings.transform)
        verified, problems = ground_truth(sim, goal)
        return dataclasses.replace(result, verified=verified, verified_problems=problems)
    finally:
        trace.close()
        sim.close()
