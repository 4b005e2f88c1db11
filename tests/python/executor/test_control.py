"""The control structures of plans, stepped tick by tick over real fluents."""
from __future__ import annotations

from typing import Any

import pytest

from executor.failures import Failure, PlanFailure
from executor.fluents import CompositeFluent, Fluent, fl_not
from executor.tasks import (Context, Decision, Loop, Monitor, Par, Pursue, Seq, Task, TaskStatus,
                            TryInOrder, WaitFor, Whenever, WithFailureHandling)
from executor.trace import Trace


class Steps(Task):
    """A leaf that takes ``n`` ticks, then succeeds or fails with ``kind``; counts its runs."""

    kind = "steps"
    runs: dict[str, int] = {}

    def __init__(self, spec: dict[str, Any], parent: Task | None) -> None:
        super().__init__(spec, parent, label=spec["name"])
        self.left = spec["n"]

    def on_start(self, ctx: Context) -> None:
        Steps.runs[self.label] = Steps.runs.get(self.label, 0) + 1

    def on_tick(self, ctx: Context) -> None:
        self.left -= 1
        if self.left > 0:
            return
        kind = self.spec.get("fail")
        if kind and Steps.runs[self.label] <= self.spec.get("fail_times", 99):
            raise PlanFailure(Failure(kind, goal=self.label, time=ctx.time))
        self.succeed(ctx, self.label)


def make(spec: Any, parent: Task | None) -> Task:
    if isinstance(spec, Task):
        spec.parent = parent
        return spec
    if spec.get("op") == "seq":
        return Seq(spec["children"], parent)
    if spec.get("op") == "handled":
        return WithFailureHandling(spec["body"], retry_up_to(spec["budget"]), parent)
    return Steps(spec, parent)


def run(task: Task, ticks: int = 100, on_tick=None) -> tuple[TaskStatus, Context]:
    ctx = Context(trace=Trace(), make=make)
    for tick in range(ticks):
        ctx.time = tick * 0.1
        ctx.tick = tick
        if on_tick is not None:
            on_tick(tick)
        if task.tick(ctx).ended:
            break
    return task.status, ctx


@pytest.fixture(autouse=True)
def fresh_counts():
    Steps.runs = {}


def test_seq_runs_children_in_order_and_fails_with_the_first_failure():
    status, ctx = run(Seq([{"name": "a", "n": 2}, {"name": "b", "n": 1, "fail": "grip_failure"},
                           {"name": "c", "n": 1}]))
    assert status is TaskStatus.FAILED
    assert "c" not in Steps.runs
    starts = [e.data["label"] for e in ctx.trace.of_kind("start")]
    assert starts == ["seq", "a", "b"]


def test_par_fails_when_one_child_fails_and_stops_the_others():
    task = Par([{"name": "slow", "n": 10}, {"name": "bad", "n": 2, "fail": "entity_lost"}])
    status, _ = run(task)
    assert status is TaskStatus.FAILED
    assert task.failure.kind == "entity_lost"
    assert task.children[0].status is TaskStatus.EVAPORATED


def test_par_succeeds_when_all_succeed():
    task = Par([{"name": "a", "n": 3}, {"name": "b", "n": 5}])
    status, ctx = run(task)
    assert status is TaskStatus.SUCCEEDED
    assert ctx.tick == 4


def test_pursue_ends_with_the_first_child_and_stops_the_rest():
    task = Pursue([{"name": "forever", "n": 10_000}, {"name": "quick", "n": 3}])
    status, ctx = run(task)
    assert status is TaskStatus.SUCCEEDED and task.result == "quick"
    assert task.children[0].status is TaskStatus.EVAPORATED
    assert ctx.tick == 2


def test_try_in_order_takes_the_first_success():
    task = TryInOrder([{"name": "a", "n": 1, "fail": "object_not_found"},
                       {"name": "b", "n": 1}, {"name": "c", "n": 1}])
    status, _ = run(task)
    assert status is TaskStatus.SUCCEEDED and task.result == "b"
    assert "c" not in Steps.runs


def test_try_in_order_fails_with_the_last_failure_when_all_fail():
    task = TryInOrder([{"name": "a", "n": 1, "fail": "object_not_found"},
                       {"name": "b", "n": 1, "fail": "location_unreachable"}])
    status, _ = run(task)
    assert status is TaskStatus.FAILED and task.failure.kind == "location_unreachable"


def retry_up_to(budget: int):
    def handler(failure: Failure, attempt: int, ctx: Context) -> Decision:
        return Decision("retry") if attempt <= budget else Decision("propagate")
    return handler


def test_with_failure_handling_retries_within_its_budget():
    task = WithFailureHandling({"name": "flaky", "n": 1, "fail": "grip_failure", "fail_times": 2},
                               retry_up_to(3))
    status, ctx = run(task)
    assert status is TaskStatus.SUCCEEDED
    assert Steps.runs["flaky"] == 3
    assert [e.data["decision"] for e in ctx.trace.of_kind("recover")] == ["retry", "retry"]


def test_with_failure_handling_propagates_when_the_budget_is_spent():
    task = WithFailureHandling({"name": "broken", "n": 1, "fail": "grip_failure"}, retry_up_to(2))
    status, _ = run(task)
    assert status is TaskStatus.FAILED
    assert Steps.runs["broken"] == 3


def test_propagate_runs_its_recovery_plan_first_then_fails():
    task = WithFailureHandling(
        {"name": "grip", "n": 1, "fail": "grip_failure"},
        lambda f, n, ctx: Decision("propagate", recovery={"name": "arm_to_safe_pose", "n": 2}))
    status, _ = run(task)
    assert status is TaskStatus.FAILED and task.failure.kind == "grip_failure"
    assert Steps.runs == {"grip": 1, "arm_to_safe_pose": 1}


def test_return_swallows_the_failure():
    task = WithFailureHandling({"name": "x", "n": 1, "fail": "location_occupied"},
                               lambda f, n, ctx: Decision("return"))
    status, _ = run(task)
    assert status is TaskStatus.SUCCEEDED


def test_unhandled_failure_propagates_to_the_parent_plan():
    inner = {"op": "handled", "budget": 0, "body": {"name": "lift", "n": 1, "fail": "entity_lost"}}
    outer = WithFailureHandling({"op": "seq", "children": [inner]}, retry_up_to(1))
    status, ctx = run(outer)
    assert status is TaskStatus.FAILED and outer.failure.kind == "entity_lost"
    assert Steps.runs["lift"] == 2
    decisions = [(e.task, e.data["decision"]) for e in ctx.trace.of_kind("recover")]
    inner_ids = {t for t, d in decisions if d == "propagate"}
    assert [d for _, d in decisions] == ["propagate", "retry", "propagate", "propagate"]
    assert len(inner_ids) == 3 and outer.id in inner_ids


def test_monitor_raises_its_failure_into_the_task_it_watches():
    touching = Fluent("touching(left)", True)
    body = Steps({"name": "lift", "n": 50}, None)
    task = Monitor(fl_not(touching), "entity_lost", body)
    status, _ = run(task, on_tick=lambda t: touching.set(False) if t == 5 else None)
    assert status is TaskStatus.FAILED and task.failure.kind == "entity_lost"
    assert body.status is TaskStatus.EVAPORATED


def test_monitor_passes_when_the_condition_never_holds():
    task = Monitor(fl_not(Fluent("touching(left)", True)), "entity_lost", {"name": "lift", "n": 3})
    status, _ = run(task)
    assert status is TaskStatus.SUCCEEDED


def test_wait_for_is_level_triggered():
    ready = Fluent("boiling", True)
    status, ctx = run(WaitFor(ready))
    assert status is TaskStatus.SUCCEEDED and ctx.tick == 0


def test_wait_for_waits_until_the_condition_holds():
    temperature = Fluent("temperature", 20.0)
    boiling = CompositeFluent("boiling", lambda t: t >= 100.0, [temperature])
    status, ctx = run(WaitFor(boiling), on_tick=lambda t: temperature.set(20.0 + 10 * t))
    assert status is TaskStatus.SUCCEEDED and ctx.tick == 8


def test_wait_for_with_a_timeout_fails_with_its_failure_kind():
    task = WaitFor(Fluent("never", False), timeout=1.0, failure_kind="object_not_found")
    status, ctx = run(task)
    assert status is TaskStatus.FAILED and task.failure.kind == "object_not_found"
    assert ctx.time == pytest.approx(1.0)


def test_wait_for_with_a_timeout_and_no_failure_returns_false():
    task = WaitFor(Fluent("never", False), timeout=0.5)
    status, _ = run(task)
    assert status is TaskStatus.SUCCEEDED and task.result is False


def test_whenever_reacts_to_pulses_not_levels():
    wet = Fluent("wet", False)
    task = Pursue([Whenever(wet, {"name": "dry", "n": 1}), {"name": "work", "n": 30}])
    flips = {3: True, 10: False, 12: True}
    status, _ = run(task, on_tick=lambda t: wet.set(flips[t]) if t in flips else None)
    assert status is TaskStatus.SUCCEEDED
    assert Steps.runs["dry"] == 2


def test_the_same_run_gives_the_same_trace():
    def once() -> list[str]:
        Steps.runs = {}
        task = Par([Seq([{"name": "a", "n": 2}, {"name": "b", "n": 3}]),
                    WithFailureHandling({"name": "c", "n": 2, "fail": "grip_failure", "fail_times": 1},
                                        retry_up_to(2))])
        _, ctx = run(task)
        return ctx.trace.lines()
    assert once() == once()


def test_whenever_runs_once_for_a_condition_that_stays_true():
    task = Pursue([Whenever(Fluent("wet", True), {"name": "dry", "n": 1}), {"name": "work", "n": 10}])
    status, _ = run(task)
    assert status is TaskStatus.SUCCEEDED and Steps.runs["dry"] == 1


def test_loop_runs_its_body_again_until_the_pursue_ends():
    temperature = Fluent("temperature", 20.0)
    boiling = CompositeFluent("boiling", lambda t: t >= 100.0, [temperature])
    task = Pursue([WaitFor(boiling), Loop({"name": "stir", "n": 2})])
    status, _ = run(task, on_tick=lambda t: temperature.set(20.0 + 8 * t))
    assert status is TaskStatus.SUCCEEDED
    assert Steps.runs["stir"] == 5
