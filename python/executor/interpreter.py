"""The plan interpreter: turns the plan dicts of the knowledge base into tasks.

Each control structure that the knowledge base's table (``prolog/control_structures.pl``)
says the executive runs has its class in ``BUILDERS``; one the table names with no class
here is an error when the interpreter is made. The compound ones come from ``tasks``; the
leaves are here: ``achieve`` (expanded through the knowledge base when it starts, skipped
when the goal holds, checked again after), ``perform`` (a basic goal of the robot interface), ``perceive`` (bind a
designator to what the camera sees now) and ``tell`` (a belief update). A plan that
transformation rules rewrote is traced with one ``transform`` event per rewrite.
"""
from __future__ import annotations

import time
from typing import Any, Callable, Protocol

from . import queries
from .bridge import KnowledgeBase
from .conditions import FluentRegistry, compile_condition
from .failures import Failure, PlanError, PlanFailure
from .tasks import (Context, Decision, Loop, Monitor, Par, Pursue, Seq, Task, TaskStatus,
                    TryInOrder, WaitFor, Whenever, WithFailureHandling)
from .vocabulary import ControlStructure



class Robot(Protocol):
    def start(self, goal: str, params: dict[str, Any]) -> Any: ...


def failure_from_dict(data: dict[str, Any], time: float) -> Failure:
    return Failure(kind=str(data["kind"]), goal=str(data.get("goal", "")),
                   parameters=dict(data.get("parameters") or {}), time=time)


class Interpreter:
    """Makes tasks from plan specs; the ``make`` of the task Context."""

    def __init__(self, kb: KnowledgeBase, robot: Robot, fluents: FluentRegistry,
                 perceive_now: Callable[[], None], odometer: Callable[[], dict[str, float]]) -> None:
        self.kb = kb
        self.robot = robot
        self.fluents = fluents
        self.perceive_now = perceive_now
        self.odometer = odometer
        self.robot_start_seconds = 0.0   # wall time the robot interface spends starting goals
        self.failures_reported = 0
        self.dispatch = dispatch(kb.control_structures)

    def __call__(self, spec: Any, parent: Task | None) -> Task:
        if not isinstance(spec, dict) or "op" not in spec:
            raise PlanError(f"malformed plan node {spec!r}")
        build = self.dispatch.get(spec["op"])
        if build is None:
            raise PlanError(f"unknown control structure {spec['op']!r} in plan node {spec!r}")
        return build(self, spec, parent)

    def _handler(self, goal: str, recoveries: str) -> Callable[[Failure, int, Context], Decision]:
        """Asks the knowledge base what the plan's recovery slot does with a failure."""
        def handle(failure: Failure, attempt: int, ctx: Context) -> Decision:
            self.failures_reported += 1
            report = {**failure.to_dict(), "id": self.failures_reported}
            answer = self.kb.once(queries.RECOVERY, {"G": goal, "R": recoveries, "F": report, "N": attempt})
            if answer is None:
                return Decision("propagate", reason="no recovery decision")
            decision = answer["D"]
            recovery = decision.get("recovery")
            return Decision(str(decision["action"]), None if recovery in (None, "null") else recovery,
                            reason=f"recover slot of {goal}")
        return handle


Build = Callable[["Interpreter", dict[str, Any], "Task | None"], Task]


def _wait_for(interpreter: Interpreter, spec: dict[str, Any], parent: Task | None) -> Task:
    timeout = spec.get("timeout")
    return WaitFor(compile_condition(spec["condition"], interpreter.fluents),
                   None if timeout in (None, "null") else float(timeout),
                   None if spec.get("failure") in (None, "null") else str(spec["failure"]),
                   parent, label=_label(parent))


# The class of each control structure the executive runs, by the name the knowledge
# base's table gives it (prolog/control_structures.pl).
BUILDERS: dict[str, Build] = {
    "seq": lambda i, spec, parent: Seq(list(spec["children"]), parent),
    "par": lambda i, spec, parent: Par(list(spec["children"]), parent),
    "pursue": lambda i, spec, parent: Pursue(list(spec["children"]), parent),
    "try_in_order": lambda i, spec, parent: TryInOrder(list(spec["children"]), parent),
    "with_failure_handling": lambda i, spec, parent: WithFailureHandling(
        spec["body"], i._handler(spec["goal"], str(spec.get("recovery", "none"))), parent, label=spec["goal"]),
    "monitor": lambda i, spec, parent: Monitor(compile_condition(spec["condition"], i.fluents),
                                               str(spec["failure"]), spec["body"], parent, label=_label(parent)),
    "wait_for": _wait_for,
    "whenever": lambda i, spec, parent: Whenever(compile_condition(spec["condition"], i.fluents),
                                                 spec["body"], parent),
    "loop": lambda i, spec, parent: Loop(spec["body"], parent),
    "achieve": lambda i, spec, parent: Achieve(spec["goal"], i, parent),
    "perform": lambda i, spec, parent: Perform(str(spec["goal"]), dict(spec.get("params") or {}), i, parent),
    "perceive": lambda i, spec, parent: Perceive(spec["designator"], i, parent),
    "tell": lambda i, spec, parent: Tell(spec["fact"], i, parent),
}


def dispatch(table: tuple[ControlStructure, ...]) -> dict[str, Build]:
    """The builders of the control structures the table says the executive runs.

    Raises PlanError naming each structure of the table that has no class here."""
    names = [cs.name for cs in table if cs.run_by == "executive"]
    missing = sorted({name for name in names if name not in BUILDERS})
    if missing:
        raise PlanError("the knowledge base's control structures " + ", ".join(missing)
                        + " (prolog/control_structures.pl) have no class in the interpreter")
    return {name: BUILDERS[name] for name in names}


def _label(parent: Task | None) -> str:
    while parent is not None:
        if isinstance(parent, Achieve):
            return parent.goal
        parent = parent.parent
    return ""


class Achieve(Task):
    """A goal: skipped when it holds, else expanded to its plan, checked again after."""

    kind = "achieve"

    def __init__(self, goal: str, interpreter: Interpreter, parent: Task | None) -> None:
        super().__init__(goal, parent, label=goal)
        self.goal = goal
        self.interpreter = interpreter
        self.body: Task | None = None

    def on_start(self, ctx: Context) -> None:
        kb = self.interpreter.kb
        if kb.holds(queries.HOLDS, {"G": self.goal}):
            ctx.trace.emit("skip", self.id, ctx.time, reason="goal holds")
            self._report(ctx, "skipped")
            self.succeed(ctx)
            return
        plan = kb.once(queries.PLAN, {"G": self.goal})["P"]
        for applied in plan.get("transformations", ()):
            ctx.trace.emit("transform", self.id, ctx.time, name=str(applied["name"]),
                           replaced=str(applied["replaced"]), by=str(applied["by"]))
        if plan.get("op") == "fail":
            self._report(ctx, "failed")
            raise PlanFailure(failure_from_dict(plan["failure"], ctx.time))
        self.body = self.child(ctx, plan)

    def on_tick(self, ctx: Context) -> None:
        status = self.body.tick(ctx)
        if status is TaskStatus.SUCCEEDED:
            kb = self.interpreter.kb
            check = kb.once(queries.POSTCONDITION, {"G": self.goal})
            verdict = str(check["R"]) if check else "ok"
            if verdict != "ok":
                self._report(ctx, "failed")
                raise PlanFailure(Failure(verdict, goal=self.goal,
                                          parameters={"postcondition": "does not hold"}, time=ctx.time))
            self._report(ctx, "succeeded")
            self.succeed(ctx, self.body.result)
        elif status is TaskStatus.FAILED:
            self._report(ctx, "failed")
            self.fail(ctx, self.body.failure)

    def _report(self, ctx: Context, outcome: str) -> None:
        self.interpreter.kb.once(queries.OUTCOME, {"G": self.goal, "I": self.id, "O": outcome,
                                             "T": round(ctx.time, 6)})


class Perform(Task):
    """A basic goal of the robot interface, running while the simulator steps."""

    kind = "perform"

    def __init__(self, goal: str, params: dict[str, Any], interpreter: Interpreter,
                 parent: Task | None) -> None:
        super().__init__(params, parent, label=goal)
        self.goal = goal
        self.params = {k: v for k, v in params.items() if v not in (None, "null")}
        self.interpreter = interpreter
        self.handle: Any = None
        self.odometer_at_start: dict[str, float] = {}
        basic = interpreter.kb.basic_goals.get(goal)
        self.moves_camera = basic is not None and basic.channel == "camera"

    def trace_data(self) -> dict[str, Any]:
        return {"params": self.params}

    def end_data(self) -> dict[str, Any]:
        """How far the base and the hands moved while this goal ran (Figure 8's sums)."""
        if not self.odometer_at_start:
            return {}
        now = self.interpreter.odometer()
        return {"moved": {k: round(now[k] - v, 6) for k, v in self.odometer_at_start.items()}}

    def on_start(self, ctx: Context) -> None:
        self.odometer_at_start = dict(self.interpreter.odometer())
        t0 = time.perf_counter()
        try:
            self.handle = self.interpreter.robot.start(self.goal, self.params)
        except (ValueError, KeyError, TypeError) as error:
            raise PlanError(f"basic goal {self.goal} {self.params}: {error}") from None
        finally:
            self.interpreter.robot_start_seconds += time.perf_counter() - t0

    def on_tick(self, ctx: Context) -> None:
        status = self.handle.status.name
        if status == "SUCCEEDED":
            if self.moves_camera:
                # The camera has come to rest at a new direction: what it sees there
                # reaches the beliefs now, not at the next periodic frame.
                self.interpreter.perceive_now()
            self.succeed(ctx, dict(self.handle.result or {}))
        elif status == "FAILED":
            failure = self.handle.failure
            raise PlanFailure(Failure(failure.kind, goal=self.goal, parameters=dict(failure.detail),
                                      time=ctx.time))

    def on_stop(self, ctx: Context) -> None:
        if self.handle is not None:
            self.handle.cancel()


class Perceive(Task):
    """Looks now and binds the designator to the best matching believed object."""

    kind = "perceive"

    def __init__(self, designator: str, interpreter: Interpreter, parent: Task | None) -> None:
        super().__init__(designator, parent, label=f"perceive({designator})")
        self.designator = designator
        self.interpreter = interpreter

    def on_tick(self, ctx: Context) -> None:
        self.interpreter.perceive_now()
        answer = self.interpreter.kb.once(queries.PERCEIVE, {"D": self.designator})
        if answer is None:
            raise PlanFailure(Failure("object_not_found", goal=self.label,
                                      designator=self.designator, time=ctx.time))
        ctx.trace.emit("bind", self.id, ctx.time, designator=self.designator, object=answer["O"])
        self.succeed(ctx, answer["O"])


class Tell(Task):
    """A belief update that a plan makes, such as the hand now holding the entity."""

    kind = "tell"

    def __init__(self, fact: str, interpreter: Interpreter, parent: Task | None) -> None:
        super().__init__(fact, parent, label=fact)
        self.interpreter = interpreter

    def on_tick(self, ctx: Context) -> None:
        result = self.interpreter.kb.once(queries.TELL, {"F": self.spec})["R"]
        self.interpreter.fluents.refresh_beliefs()
        if result != "ok":
            raise PlanFailure(failure_from_dict(result, ctx.time))
        self.succeed(ctx)
