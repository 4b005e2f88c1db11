"""One boundary between the languages: every query the executor sends is a constant of
``executor.queries``, and each calls a predicate that ``prolog/executive.pl`` exports."""
from __future__ import annotations

import ast
import re
from pathlib import Path

from executor import queries
from executor.bridge import KnowledgeBase

EXECUTOR = Path(queries.__file__).resolve().parent
QUERY_TEXT = re.compile(r"^\s*[a-z_]+:[a-z_]+(\(|$)")


def test_every_query_calls_an_export_of_the_executive_module():
    kb = KnowledgeBase()
    exports = {(str(row["N"]), int(row["A"])) for row in
               kb.solutions("module_property(executive, exports(_Es)), member(N/A, _Es)")}
    texts = {name: value for name, value in vars(queries).items() if name.isupper()}
    assert len(texts) >= 30
    for name, text in texts.items():
        module, _, call = text.partition(":")
        assert module == "executive", (name, text)
        functor = call.split("(", 1)[0]
        arity = 0 if "(" not in call else call.count(",") + 1
        assert (functor, arity) in exports, (name, text)


def test_no_module_but_queries_holds_a_query_text():
    found = []
    for path in sorted(EXECUTOR.glob("*.py")):
        if path.name == "queries.py":
            continue
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and QUERY_TEXT.match(node.value):
                found.append(f"{path.name}:{node.lineno}: {node.value}")
    assert found == []
