"""The simulator's layers: its modules import one another without a circle, and only the
package's `__init__.py` imports `sim.py` (python/sim/README.md, "Layers").

Every import counts, also one under `if TYPE_CHECKING:` or inside a function: a circle
held apart only by when it runs is still a circle for the reader.
"""
from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[3] / "python" / "sim"
NAME = PACKAGE.name


def _imported(tree: ast.AST, modules: set[str]) -> set[str]:
    """The package's modules a module's syntax tree imports."""
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                if parts[0] == NAME:
                    out.add(parts[1] if len(parts) > 1 else "__init__")
        elif isinstance(node, ast.ImportFrom):
            if node.level > 1:
                continue
            if node.level == 1:
                target = node.module
            elif node.module is not None and node.module.split(".")[0] == NAME:
                target = node.module.partition(".")[2] or None
            else:
                continue
            if target is not None:
                out.add(target.split(".")[0])
            else:   # from . import name: a module of the package, or a name of __init__
                out |= {a.name if a.name in modules else "__init__" for a in node.names}
    return out


def import_graph(package: Path = PACKAGE) -> dict[str, set[str]]:
    """Module name -> the package's modules it imports."""
    files = {path.stem: path for path in sorted(package.glob("*.py"))}
    return {name: _imported(ast.parse(path.read_text(), str(path)), set(files)) - {name}
            for name, path in files.items()}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """A circle of imports as [a, b, ..., a], or None (depth-first search)."""
    state: dict[str, str] = {}
    path: list[str] = []

    def visit(module: str) -> list[str] | None:
        state[module] = "open"
        path.append(module)
        for other in sorted(graph.get(module, ())):
            if state.get(other) == "open":
                return path[path.index(other):] + [other]
            if other not in state:
                found = visit(other)
                if found is not None:
                    return found
        path.pop()
        state[module] = "done"
        return None

    for module in sorted(graph):
        if module not in state:
            found = visit(module)
            if found is not None:
                return found
    return None


def test_graph_sees_every_kind_of_import(tmp_path):
    (tmp_path / "a.py").write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .b import B\n")
    (tmp_path / "b.py").write_text("def f():\n    from . import c\n")
    (tmp_path / "c.py").write_text(f"import {NAME}.a\nfrom {NAME} import Thing\n")
    graph = import_graph(tmp_path)
    assert graph == {"a": {"b"}, "b": {"c"}, "c": {"a", "__init__"}}
    assert find_cycle(graph) == ["a", "b", "c", "a"]


def test_no_import_circle():
    cycle = find_cycle(import_graph())
    assert cycle is None, f"python/sim imports in a circle: {' -> '.join(cycle or [])}"


def test_only_init_imports_sim():
    importers = sorted(name for name, imports in import_graph().items() if "sim" in imports and name != "__init__")
    assert not importers, f"modules that import sim.py: {', '.join(importers)}"
