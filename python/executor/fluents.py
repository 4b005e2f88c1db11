"""Fluents: values that notify on change, and networks of them.

Semantics after CRAM: setting a fluent notifies its observers only when the value
really changes; a composite fluent is recomputed when one of its inputs changes and
notifies only when its own value changes; composites are held weakly by their inputs,
so a dropped network is freed. ``pulses`` counts changes, so ``whenever`` reacts to an
edge, not to a level.
"""
from __future__ import annotations

import weakref
from typing import Any, Callable, Iterable


class Fluent:
    """A named value that notifies its observers when it changes."""

    __slots__ = ("name", "_value", "pulses", "_observers", "__weakref__")

    def __init__(self, name: str, value: Any = None) -> None:
        self.name = name
        self._value = value
        self.pulses = 0
        # Insertion-ordered, so that a network notifies in the same order every run.
        self._observers: weakref.WeakKeyDictionary[CompositeFluent, None] = weakref.WeakKeyDictionary()

    @property
    def value(self) -> Any:
        return self._value

    def set(self, value: Any) -> bool:
        """Set the value; returns True and notifies when it changed."""
        if value == self._value:
            return False
        self._value = value
        self.pulses += 1
        for observer in list(self._observers.keys()):
            observer.recompute()
        return True

    def observe(self, composite: CompositeFluent) -> None:
        self._observers[composite] = None

    def __repr__(self) -> str:
        return f"Fluent({self.name}={self._value!r})"


class CompositeFluent(Fluent):
    """A fluent computed by ``function`` from the values of ``inputs``."""

    __slots__ = ("_function", "_inputs")

    def __init__(self, name: str, function: Callable[..., Any], inputs: Iterable[Fluent]) -> None:
        self._function = function
        self._inputs = tuple(inputs)
        super().__init__(name, function(*(f.value for f in self._inputs)))
        for fluent in self._inputs:
            fluent.observe(self)

    def recompute(self) -> None:
        self.set(self._function(*(f.value for f in self._inputs)))


def fl_not(fluent: Fluent) -> CompositeFluent:
    return CompositeFluent(f"not({fluent.name})", lambda v: not v, [fluent])


def fl_and(fluents: list[Fluent]) -> CompositeFluent:
    names = ",".join(f.name for f in fluents)
    return CompositeFluent(f"and({names})", lambda *vs: all(vs), fluents)


def fl_or(fluents: list[Fluent]) -> CompositeFluent:
    names = ",".join(f.name for f in fluents)
    return CompositeFluent(f"or({names})", lambda *vs: any(vs), fluents)


def fl_compare(op: str, fluent: Fluent, threshold: float) -> CompositeFluent:
    tests: dict[str, Callable[[Any], bool]] = {
        ">": lambda v: v is not None and v > threshold,
        "<": lambda v: v is not None and v < threshold,
        ">=": lambda v: v is not None and v >= threshold,
        "=<": lambda v: v is not None and v <= threshold,
    }
    if op not in tests:
        raise ValueError(f"unknown comparison {op!r}")
    return CompositeFluent(f"{fluent.name}{op}{threshold}", tests[op], [fluent])
