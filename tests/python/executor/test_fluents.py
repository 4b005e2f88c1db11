"""Fluents: notification on change only, composite networks, weak references."""
from __future__ import annotations

import gc

from executor.fluents import CompositeFluent, Fluent, fl_and, fl_compare, fl_not, fl_or


def test_setting_the_same_value_does_not_notify():
    f = Fluent("x", 1)
    assert f.set(1) is False and f.pulses == 0
    assert f.set(2) is True and f.pulses == 1


def test_composite_recomputes_when_an_input_changes():
    a, b = Fluent("a", 1), Fluent("b", 2)
    total = CompositeFluent("sum", lambda x, y: x + y, [a, b])
    a.set(5)
    assert total.value == 7


def test_composite_notifies_only_when_its_own_value_changes():
    temperature = Fluent("t", 20.0)
    hot = fl_compare(">", temperature, 99.0)
    temperature.set(50.0)
    temperature.set(60.0)
    assert hot.pulses == 0
    temperature.set(100.0)
    assert hot.value is True and hot.pulses == 1


def test_networks_of_composites():
    left, right = Fluent("l", True), Fluent("r", True)
    lost = fl_or([fl_not(left), fl_not(right)])
    both = fl_and([left, right])
    right.set(False)
    assert lost.value is True and both.value is False


def test_dropped_networks_are_freed():
    source = Fluent("s", 0)
    CompositeFluent("tmp", lambda v: v * 2, [source])
    gc.collect()
    assert len(source._observers) == 0
