"""Cooperative tasks and the control structures of plans.

Every task is stepped once per control tick by its parent, so concurrency is
deterministic: ``par`` and ``pursue`` tick their children in order within one tick, and
a child that ends at once lets the next one start in the same tick. Children are made
lazily from their plan specs, when they start, so an ``achieve`` is expanded against the
beliefs of that moment.

The rules over (running, succeeded, failed) children follow CRAM: ``par`` fails when one
child fails and succeeds when all succeed; ``pursue`` ends with the first child to end
and stops the others; ``try_in_order`` succeeds with the first child that succeeds.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any, Callable, Protocol

from .failures import Failure, PlanFailure
from .fluents import Fluent
from .trace import Trace


class TaskStatus(enum.Enum):
    CREATED = "created"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    EVAPORATED = "evaporated"

    @property
    def ended(self) -> bool:
        return self in (TaskStatus.SUCCEEDED, TaskStatus.FAILED, TaskStatus.EVAPORATED)


class TaskFactory(Protocol):
    def __call__(self, spec: Any, parent: Task | None) -> Task: ...


@dataclass
class Context:
    """What a task sees while it is stepped: the clock, the trace and the task factory."""

    trace: Trace
    make: TaskFactory
    time: float = 0.0
    tick: int = 0


class Task:
    """A node of the task tree. Subclasses implement ``on_start``, ``on_tick``, ``on_stop``."""

    kind = "task"

    def __init__(self, spec: Any = None, parent: Task | None = None, label: str = "") -> None:
        self.spec = spec
        self.parent = parent
        self.label = label or self.kind
        self.status = TaskStatus.CREATED
        self.failure: Failure | None = None
        self.result: Any = None
        self.id = 0
        self.children: list[Task] = []
        self.started_at = 0.0

    # -- life cycle -------------------------------------------------------------------
    def tick(self, ctx: Context) -> TaskStatus:
        try:
            if self.status is TaskStatus.CREATED:
                self.id = ctx.trace.new_task_id()
                self.started_at = ctx.time
                self.status = TaskStatus.RUNNING
                ctx.trace.emit("start", self.id, ctx.time, kind=self.kind, label=self.label,
                               parent=self.parent.id if self.parent else 0, **self.trace_data())
                self.on_start(ctx)
            if self.status is TaskStatus.RUNNING:
                self.on_tick(ctx)
        except PlanFailure as failure:
            self.fail(ctx, failure.failure)
        return self.status

    def stop(self, ctx: Context) -> None:
        """Stop a running task and its children (the task evaporates)."""
        if self.status is not TaskStatus.RUNNING:
            return
        for child in self.children:
            child.stop(ctx)
        self.on_stop(ctx)
        self._end(ctx, TaskStatus.EVAPORATED)

    def succeed(self, ctx: Context, result: Any = None) -> None:
        self.result = result
        self._end(ctx, TaskStatus.SUCCEEDED)

    def fail(self, ctx: Context, failure: Failure) -> None:
        for child in self.children:
            child.stop(ctx)
        self.failure = failure
        self._end(ctx, TaskStatus.FAILED)

    def _end(self, ctx: Context, status: TaskStatus) -> None:
        if self.status.ended:
            return
        self.status = status
        data: dict[str, Any] = {"status": status.value}
        if self.failure is not None and status is TaskStatus.FAILED:
            data["failure"] = self.failure.to_dict()
        data.update(self.end_data())
        ctx.trace.emit("end", self.id, ctx.time, **data)

    def child(self, ctx: Context, spec: Any) -> Task:
        task = ctx.make(spec, self)
        self.children.append(task)
        return task

    # -- hooks --------------------------------------------------------------------------
    def trace_data(self) -> dict[str, Any]:
        return {}

    def end_data(self) -> dict[str, Any]:
        return {}

    def on_start(self, ctx: Context) -> None:
        pass

    def on_tick(self, ctx: Context) -> None:
        pass

    def on_stop(self, ctx: Context) -> None:
        pass


class Seq(Task):
    """Children one after the other; fails with the first failure."""

    kind = "seq"

    def __init__(self, specs: list[Any], parent: Task | None = None, label: str = "") -> None:
        super().__init__(specs, parent, label)
        self.index = 0
        self.current: Task | None = None

    def on_tick(self, ctx: Context) -> None:
        while self.index < len(self.spec):
            if self.current is None:
                self.current = self.child(ctx, self.spec[self.index])
            status = self.current.tick(ctx)
            if status is TaskStatus.SUCCEEDED:
                self.index += 1
                self.current = None
                continue
            if status is TaskStatus.FAILED:
                self.fail(ctx, self.current.failure)
            return
        self.succeed(ctx)


class Par(Task):
    """All children at once; fails when one fails, succeeds when all succeed."""

    kind = "par"

    def on_start(self, ctx: Context) -> None:
        for spec in self.spec:
            self.child(ctx, spec)

    def on_tick(self, ctx: Context) -> None:
        for task in self.children:
            if task.tick(ctx) is TaskStatus.FAILED:
                self.fail(ctx, task.failure)
                return
        if all(t.status is TaskStatus.SUCCEEDED for t in self.children):
            self.succeed(ctx)


class Pursue(Par):
    """All children at once; ends as the first child ends, and stops the others."""

    kind = "pursue"

    def on_tick(self, ctx: Context) -> None:
        for task in self.children:
            status = task.tick(ctx)
            if status is TaskStatus.FAILED:
                self.fail(ctx, task.failure)
                return
            if status is TaskStatus.SUCCEEDED:
                for other in self.children:
                    other.stop(ctx)
                self.succeed(ctx, task.result)
                return


class TryInOrder(Seq):
    """Children one after the other until one succeeds; fails with the last failure."""

    kind = "try_in_order"

    def on_tick(self, ctx: Context) -> None:
        last: Failure | None = None
        while self.index < len(self.spec):
            if self.current is None:
                self.current = self.child(ctx, self.spec[self.index])
            status = self.current.tick(ctx)
            if status is TaskStatus.SUCCEEDED:
                self.succeed(ctx, self.current.result)
                return
            if status is TaskStatus.FAILED:
                last = self.current.failure
                self.index += 1
                self.current = None
                if self.index < len(self.spec):
                    ctx.trace.emit("recover", self.id, ctx.time, failure=last.kind,
                                   origin={"goal": last.goal, "time": round(last.time, 6)},
                                   decision="next", attempt=self.index, reason="the next alternative")
                continue
            return
        if last is None:
            raise PlanFailure(Failure("object_not_found", goal=self.label, time=ctx.time))
        self.fail(ctx, last)


@dataclass(frozen=True)
class Decision:
    """What a failure handler decided: ``retry`` (after an optional recovery plan),
    ``return`` (swallow the failure), or ``propagate`` (after an optional recovery plan,
    such as moving the arm to a safe pose before the failure goes up)."""

    action: str
    recovery: Any = None
    reason: str = ""


Handler = Callable[[Failure, int, Context], Decision]


class WithFailureHandling(Task):
    """Runs ``body``; on failure asks ``handler`` what to do, with the number of failures
    of that kind so far (one retry budget a kind, as CRAM's named retry counters)."""

    kind = "with_failure_handling"

    def __init__(self, body: Any, handler: Handler, parent: Task | None = None, label: str = "") -> None:
        super().__init__(body, parent, label)
        self.handler = handler
        self.attempts: dict[str, int] = {}
        self.propagating: Failure | None = None
        self.current: Task | None = None

    def on_tick(self, ctx: Context) -> None:
        if self.current is None:
            self.current = self.child(ctx, self.spec)
        status = self.current.tick(ctx)
        if self.propagating is not None:
            if status.ended:
                self.fail(ctx, self.propagating)
            return
        if status is TaskStatus.SUCCEEDED:
            self.succeed(ctx, self.current.result)
        elif status is TaskStatus.FAILED:
            failure = self.current.failure
            attempt = self.attempts[failure.kind] = self.attempts.get(failure.kind, 0) + 1
            decision = self.handler(failure, attempt, ctx)
            ctx.trace.emit("recover", self.id, ctx.time, failure=failure.kind,
                           origin={"goal": failure.goal, "time": round(failure.time, 6)},
                           decision=decision.action, attempt=attempt, reason=decision.reason)
            if decision.action == "retry":
                body = self.spec if decision.recovery is None else {
                    "op": "seq", "children": [decision.recovery, self.spec]}
                self.current = self.child(ctx, body)
            elif decision.action == "return":
                self.succeed(ctx, {"recovered_from": failure.kind})
            elif decision.recovery is not None:
                self.propagating = failure
                self.current = self.child(ctx, decision.recovery)
            else:
                self.fail(ctx, failure)


class Monitor(Task):
    """Runs ``body`` while watching ``condition``; when it holds, the body is stopped and
    the monitor fails with ``failure_kind``."""

    kind = "monitor"

    def __init__(self, condition: Fluent, failure_kind: str, body: Any,
                 parent: Task | None = None, label: str = "") -> None:
        super().__init__(body, parent, label)
        self.condition = condition
        self.failure_kind = failure_kind
        self.body: Task | None = None

    def trace_data(self) -> dict[str, Any]:
        return {"condition": self.condition.name, "failure": self.failure_kind}

    def on_tick(self, ctx: Context) -> None:
        if self.body is None:
            self.body = self.child(ctx, self.spec)
        if self.condition.value:
            raise PlanFailure(Failure(self.failure_kind, goal=self.label,
                                      parameters={"condition": self.condition.name}, time=ctx.time))
        status = self.body.tick(ctx)
        if status is TaskStatus.SUCCEEDED:
            self.succeed(ctx, self.body.result)
        elif status is TaskStatus.FAILED:
            self.fail(ctx, self.body.failure)


class WaitFor(Task):
    """Level-triggered wait: ends at once if ``condition`` holds. With a timeout it
    fails with ``failure_kind`` on expiry, or succeeds with result False when none is given."""

    kind = "wait_for"

    def __init__(self, condition: Fluent, timeout: float | None = None, failure_kind: str | None = None,
                 parent: Task | None = None, label: str = "") -> None:
        super().__init__(None, parent, label)
        self.condition = condition
        self.timeout = timeout
        self.failure_kind = failure_kind

    def trace_data(self) -> dict[str, Any]:
        return {"condition": self.condition.name, "timeout": self.timeout}

    def on_tick(self, ctx: Context) -> None:
        if self.condition.value:
            self.succeed(ctx, True)
        elif self.timeout is not None and ctx.time - self.started_at >= self.timeout:
            if self.failure_kind is None:
                self.succeed(ctx, False)
            else:
                raise PlanFailure(Failure(self.failure_kind, goal=self.label,
                                          parameters={"timeout": self.timeout}, time=ctx.time))


class Whenever(Task):
    """Runs ``body`` when it starts with ``condition`` true, and then each time the
    condition becomes true again (a pulse, not a level: a condition that stays true
    runs the body once). Never ends by itself, so it lives inside a ``pursue``; a
    failing body fails the task. ``loop`` is the structure for "again and again"."""

    kind = "whenever"

    def __init__(self, condition: Fluent, body: Any, parent: Task | None = None, label: str = "") -> None:
        super().__init__(body, parent, label)
        self.condition = condition
        self.seen_pulses = -1
        self.body: Task | None = None

    def trace_data(self) -> dict[str, Any]:
        return {"condition": self.condition.name}

    def on_tick(self, ctx: Context) -> None:
        if self.body is None:
            fresh = self.condition.pulses != self.seen_pulses
            if fresh and self.condition.value:
                self.seen_pulses = self.condition.pulses
                self.body = self.child(ctx, self.spec)
            else:
                self.seen_pulses = self.condition.pulses
                return
        status = self.body.tick(ctx)
        if status is TaskStatus.FAILED:
            self.fail(ctx, self.body.failure)
        elif status is TaskStatus.SUCCEEDED:
            self.body = None


class Loop(Task):
    """Runs ``body`` again each time it succeeds; fails when it fails. Never ends by
    itself, so it lives inside a ``pursue`` (stir until the water boils)."""

    kind = "loop"

    def __init__(self, body: Any, parent: Task | None = None, label: str = "") -> None:
        super().__init__(body, parent, label)
        self.body: Task | None = None
        self.rounds = 0

    def on_tick(self, ctx: Context) -> None:
        if self.body is None:
            self.rounds += 1
            self.body = self.child(ctx, self.spec)
        status = self.body.tick(ctx)
        if status is TaskStatus.FAILED:
            self.fail(ctx, self.body.failure)
        elif status is TaskStatus.SUCCEEDED:
            self.body = None
