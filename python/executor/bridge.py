"""The janus bridge: the one module through which Python talks to the knowledge base.

Query strings are constants; values travel in the inputs dict. Prolog exceptions become
``KBError`` with the Prolog message intact.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Iterator

from . import queries
from .failures import declare_failure_kinds
from .swipl_home import PROJECT_ROOT, ensure_swi_home
from .vocabulary import basic_goals_from, control_structures_from

ensure_swi_home()
import janus_swi as janus  # noqa: E402  (must follow ensure_swi_home)

KB_FILE = PROJECT_ROOT / "prolog" / "kb.pl"


class KBError(Exception):
    """A Prolog error raised by a query, with its message as Prolog prints it."""

    def __init__(self, message: str, term: str = "") -> None:
        super().__init__(message)
        self.term = term


def _kb_error(error: Exception) -> KBError:
    text = str(error)
    term = ""
    if isinstance(error, janus.PrologError):
        term = str(getattr(error, "term", "") or "")
    return KBError(text, term)


class KnowledgeBase:
    """The Prolog knowledge base, loaded once per process (Prolog is one per process),
    and the tables of its vocabularies: the failure kinds (``failures.failure_kinds``),
    the basic goals and the control structures."""

    _loaded: set[Path] = set()

    def __init__(self, files: tuple[Path, ...] = (KB_FILE,), user_files: tuple[Path, ...] = ()) -> None:
        """The project's files, then a user's files of plans, heuristics, classes and
        recovery (``--load``), each checked with its file and line (KBError)."""
        # Called before each query (not within one): a caller that holds news the
        # knowledge base has not heard yet sends it here, so that every query sees it.
        self.before_query: Callable[[], None] | None = None
        self._syncing = False
        for file in files:
            if file not in KnowledgeBase._loaded:
                try:
                    janus.consult(str(file))
                except janus.PrologError as error:
                    raise _kb_error(error) from None
                KnowledgeBase._loaded.add(file)
        for file in user_files:
            path = Path(file).resolve()
            if path not in KnowledgeBase._loaded:
                if self.once(queries.LOAD, {"F": str(path)}) is None:
                    raise KBError(f"{path}: the file loaded, but its plans do not pass plan_check")
                KnowledgeBase._loaded.add(path)
        answer = self.once(queries.FAILURE_KINDS)
        if answer is None:
            raise KBError("the knowledge base declares no failure kinds")
        declare_failure_kinds([str(kind) for kind in answer["K"]])
        # The vocabularies of the plans, declared once in Prolog (vocabulary.py).
        self.basic_goals = basic_goals_from(self.once(queries.BASIC_GOALS)["B"])
        self.control_structures = control_structures_from(self.once(queries.CONTROL_STRUCTURES)["C"])

    def once(self, query: str, inputs: dict[str, Any] | None = None) -> dict[str, Any] | None:
        """First solution of ``query`` as a dict of its variables, or None if it fails."""
        self._sync()
        try:
            answer = janus.query_once(query, dict(inputs or {}))
        except janus.PrologError as error:
            raise _kb_error(error) from None
        return answer if answer.get("truth") is True else None

    def holds(self, query: str, inputs: dict[str, Any] | None = None) -> bool:
        return self.once(query, inputs) is not None

    def solutions(self, query: str, inputs: dict[str, Any] | None = None,
                  limit: int | None = None) -> list[dict[str, Any]]:
        """All (or the first ``limit``) solutions of ``query``."""
        found: list[dict[str, Any]] = []
        self._sync()
        try:
            for answer in self._iterate(query, inputs):
                found.append(answer)
                if limit is not None and len(found) >= limit:
                    break
        except janus.PrologError as error:
            raise _kb_error(error) from None
        return found

    def _sync(self) -> None:
        if self.before_query is None or self._syncing:
            return
        self._syncing = True
        try:
            self.before_query()
        finally:
            self._syncing = False

    def _iterate(self, query: str, inputs: dict[str, Any] | None) -> Iterator[dict[str, Any]]:
        solutions = janus.query(query, dict(inputs or {}))
        try:
            yield from solutions
        finally:
            solutions.close()
