"""The subgoal hierarchy of a goal, as in the paper's Figure 6: which goals its plans
achieve, down to the basic goals of the robot interface, each with its level; drawn as
indented text, as Graphviz DOT, or as SVG by Graphviz's ``dot``.
"""
from __future__ import annotations

import shutil
import subprocess
from dataclasses import dataclass

from . import queries
from .bridge import KnowledgeBase
from .usage import UsageError


# Performed basic goals and perception have no plan: the robot interface does them.
ROBOT_INTERFACE = "robot interface"
LEVEL_COLOURS = {"activity": "#f4c7a1", "higher_level": "#f7e3a3", "basic_manipulation": "#c9e4b4",
                 "basic_goal": "#b9d7ea", ROBOT_INTERFACE: "#dddddd"}


@dataclass(frozen=True)
class Hierarchy:
    """Goal names, their levels and subgoal edges, from ``root`` down to ``max_depth``."""

    root: str
    levels: dict[str, str]
    edges: tuple[tuple[str, str], ...]
    max_depth: int

    def children(self, name: str) -> list[str]:
        return [s for g, s in self.edges if g == name]

    def depth(self) -> int:
        """Levels of the hierarchy: goals on its longest path without a repeated goal."""
        def longest(name: str, path: frozenset[str]) -> int:
            below = [longest(s, path | {s}) for s in self.children(name) if s not in path]
            return 1 + max(below, default=0)
        return longest(self.root, frozenset({self.root}))


def build_hierarchy(kb: KnowledgeBase, goal: str, max_depth: int = 12) -> Hierarchy:
    """The hierarchy below ``goal`` (a name or a term; its name counts)."""
    answer = kb.once(queries.GOAL_NAME, {"G": goal})
    if answer is None:
        raise UsageError(f"{goal!r} is no goal name or term")
    root = str(answer["N"])
    if not kb.holds(queries.LEVEL, {"N": root}):
        raise UsageError(f"no plan for a goal named {root!r} (try: chores query 'goal_level(N, L)')")
    levels: dict[str, str] = {}
    edges: list[tuple[str, str]] = []
    frontier = [(root, 0)]
    while frontier:
        name, depth = frontier.pop(0)
        if name in levels:
            continue
        levels[name] = _level(kb, name)
        if depth >= max_depth:
            continue
        for row in kb.solutions(queries.SUBGOALS, {"N": name}):
            sub = str(row["S"])
            if (name, sub) not in edges:
                edges.append((name, sub))
                frontier.append((sub, depth + 1))
    for _, sub in edges:
        levels.setdefault(sub, _level(kb, sub))
    return Hierarchy(root, levels, tuple(edges), max_depth)


def _level(kb: KnowledgeBase, name: str) -> str:
    answer = kb.once(queries.LEVEL, {"N": name})
    if answer is not None:
        return str(answer["L"])
    if name == "perceive" or kb.holds(queries.BASIC, {"N": name}):
        return ROBOT_INTERFACE
    return "unknown"


def indented(hierarchy: Hierarchy) -> str:
    """The hierarchy as an indented list, a goal again under each goal that uses it."""
    lines: list[str] = []

    def walk(name: str, depth: int, path: tuple[str, ...]) -> None:
        lines.append("  " * depth + name)
        if name in path or depth >= hierarchy.max_depth:
            return
        for sub in hierarchy.children(name):
            walk(sub, depth + 1, path + (name,))
    walk(hierarchy.root, 0, ())
    return "\n".join(lines) + "\n"


def _quoted(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(hierarchy: Hierarchy) -> str:
    """The hierarchy as a Graphviz digraph: one node per goal, labelled with its level
    and coloured by it, goals of one level on one rank where the edges allow."""
    lines = [f"digraph {_quoted(hierarchy.root)} {{",
             "  rankdir=LR; nodesep=0.12; ranksep=0.5;",
             '  node [shape=box, style="rounded,filled", fontname="Helvetica", fontsize=10];',
             '  edge [color="#777777", arrowsize=0.6];',
             f"  label={_quoted(f'subgoal hierarchy of {hierarchy.root}: {hierarchy.depth()} levels')};",
             "  labelloc=t; fontname=Helvetica;"]
    for name, level in hierarchy.levels.items():
        colour = LEVEL_COLOURS.get(level, "#ffffff")
        label = _quoted(name)[:-1] + "\\n" + level.replace("_", " ") + '"'
        lines.append(f"  {_quoted(name)} [label={label}, fillcolor={_quoted(colour)}];")
    for goal, sub in hierarchy.edges:
        lines.append(f"  {_quoted(goal)} -> {_quoted(sub)};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def to_svg(dot: str) -> str:
    """SVG drawn by Graphviz's ``dot`` from DOT text."""
    binary = shutil.which("dot")
    if binary is None:
        raise UsageError("Graphviz's dot is not installed: run `make setup` (apt package graphviz)")
    done = subprocess.run([binary, "-Tsvg"], input=dot, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise UsageError(f"dot failed: {done.stderr.strip()}")
    return done.stdout
