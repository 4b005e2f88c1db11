"""The executive: runs a goal's plan against the simulator, tick by tick.

Each control tick reads the robot's state into the fluents and the beliefs, feeds the
camera's percepts to the beliefs every ``percept_period`` seconds, steps the task tree
once, then steps the physics. The robot's state reaches the beliefs when the knowledge
base is next asked anything: what changed since it was last told is sent before the
query, so that every query sees this tick's state and a tick without one costs no call.
Nothing here reads the simulator's ground truth: the plans see the robot's own state and
what it perceived.
"""
from __future__ import annotations

import math
import time as wallclock
from dataclasses import dataclass, field
from typing import Any

from . import queries
from .accounting import ended_by, failure_kinds, failure_summary
from .bridge import KBError, KnowledgeBase
from .conditions import FluentRegistry
from .interpreter import Interpreter
from .statistics import execution_statistics
from .tasks import Context, Task, TaskStatus
from .trace import Trace
from .vocabulary import check_robot_goals


# The base turns on the spot while it rotates and translates slower than 5 mm/s: the
# kinematic base holds x and y exactly while it turns in place, and even the first tick
# of a drive from rest (0.8 m/s^2) moves it faster than that.
IN_PLACE_SPEED = 0.005      # m/s
TURN_MIN_RATE = 0.01        # rad/s: slower rotation is rounding of the pose


@dataclass(frozen=True)
class RunResult:
    """The outcome of one run of a goal. ``verified`` is the simulator's ground-truth
    check of the goal after the run (None where there is none) and ``verified_problems``
    what that check found wrong; ``odometry`` how far the
    base drove (m), turned on the spot and turned in all (degrees), and the hands moved
    (m)."""

    goal: str
    seed: int
    success: bool
    sim_time_s: float
    wall_time_s: float
    step_time_s: float
    ticks: int
    failure: dict[str, Any] | None
    failures: list[dict[str, Any]] = field(default_factory=list)
    injected_faults: list[dict[str, Any]] = field(default_factory=list)
    statistics: dict[str, dict[str, Any]] = field(default_factory=dict)
    odometry: dict[str, float] = field(default_factory=dict)
    verified: bool | None = None
    verified_problems: list[str] = field(default_factory=list)
    transformations: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        return {"goal": self.goal, "seed": self.seed, "success": self.success,
                "verified": self.verified, "verified_problems": self.verified_problems,
                "sim_time_s": round(self.sim_time_s, 3), "wall_time_s": round(self.wall_time_s, 3),
                "failures": self.failures, "injected_faults": self.injected_faults,
                "final_failure": self.failure, "failure_kinds": failure_kinds(self.failures),
                "ended_by": ended_by(self.success, self.failure),
                "statistics": self.statistics, "odometry": self.odometry,
                "transformations": self.transformations}


class Executive:
    """Runs goals on one simulator with one knowledge base."""

    def __init__(self, sim: Any, kb: KnowledgeBase, trace: Trace | None = None,
                 steps_per_tick: int = 8, percept_period: float | None = None) -> None:
        check_robot_goals(kb.basic_goals, sim.robot.GOALS)
        self.sim = sim
        self.kb = kb
        self.trace = trace if trace is not None else Trace()
        self.steps_per_tick = steps_per_tick
        # The perception cycle the heuristics assume (a door's state seen within it).
        self.percept_period = percept_period if percept_period is not None \
            else float(kb.once(queries.PERCEPT_PERIOD)["P"])
        self.fluents = FluentRegistry(lambda q: kb.holds(queries.BELIEVED, {"Q": q}))
        self.interpreter = Interpreter(kb, sim.robot, self.fluents, self.perceive_now, lambda: self.odometer)
        # Distances the robot's own state shows: the base's translation (m), its
        # rotation on the spot and all its rotation, on the spot or while driving (rad),
        # the hands' paths (m). A turn on the spot is also traced, from start to end.
        self.odometer = {"base": 0.0, "turn": 0.0, "rotation": 0.0, "left": 0.0, "right": 0.0}
        self._turn: tuple[float, float] | None = None   # (start, angle so far) of a turn
        self._next_percept = 0.0
        self._last_state: dict[str, Any] = {}
        self._untold: dict[str, Any] = {}   # robot state the beliefs have not heard yet
        self._sensing = 0.0
        # Per control tick: the executive's own reasoning (beliefs, fluents, the task
        # tree), without the simulated sensors it reads, the robot interface's own
        # motion planning when it starts a basic goal, and the kinematics of the geometric
        # oracle's answers (both measured apart), when a run measures ticks.
        self.tick_seconds: list[float] = []

    def perceive_now(self) -> None:
        """Feed what the camera sees now to the beliefs."""
        t0 = wallclock.perf_counter()
        seen = self.sim.perceive()
        self._sensing += wallclock.perf_counter() - t0
        percepts = [p.as_dict() for p in seen]
        expected = self.kb.once(queries.PERCEPTS, {"P": percepts, "T": round(self.sim.time, 6)})["E"]
        if expected:
            # Believed things the camera did not see: is the place where each should be
            # in view and empty (a depth image would show the floor or the board behind)?
            t0 = wallclock.perf_counter()
            clear = self.sim.camera.views_clear([tuple(e[1:]) for e in expected])
            self._sensing += wallclock.perf_counter() - t0
            absent = [e[0] for e, empty in zip(expected, clear) if empty]
            if absent:
                self.kb.once(queries.UNSEEN, {"O": absent})
        self.fluents.refresh_beliefs()
        self._next_percept = self.sim.time + self.percept_period

    def _update_robot_state(self) -> None:
        """Feed the robot's state to the fluents, and what changed of it to the beliefs."""
        t0 = wallclock.perf_counter()
        state = self.sim.robot.state()
        self._sensing += wallclock.perf_counter() - t0
        self.fluents.update_from_state(state)
        current = robot_state_dict(state)
        self._advance_odometer(current)
        self._untold.update((k, v) for k, v in current.items() if self._last_state.get(k) != v)
        self._last_state = current

    def _tell_robot_state(self) -> None:
        """Send the robot state that changed since the beliefs last heard of it."""
        if self._untold:
            untold, self._untold = self._untold, {}
            self.kb.once(queries.ROBOT_STATE, {"S": untold})

    def _robot_seconds(self) -> float:
        """Wall time so far in the robot's sensors, motion planning and kinematics."""
        return self._sensing + self.interpreter.robot_start_seconds + self.sim.oracle_seconds

    def _advance_odometer(self, current: dict[str, Any]) -> None:
        last = self._last_state
        if not last:
            return
        (x0, y0, a0), (x1, y1, a1) = last["base"], current["base"]
        dt = current["time"] - last["time"]
        driven = math.hypot(x1 - x0, y1 - y0)
        rotated = abs(math.atan2(math.sin(a1 - a0), math.cos(a1 - a0)))
        self.odometer["base"] += driven
        self.odometer["rotation"] += rotated
        for arm in ("left", "right"):
            self.odometer[arm] += math.dist(last["hand_positions"][arm], current["hand_positions"][arm])
        if dt <= 0:
            return
        if driven < IN_PLACE_SPEED * dt and rotated > TURN_MIN_RATE * dt:
            self.odometer["turn"] += rotated
            start, angle = self._turn if self._turn is not None else (last["time"], 0.0)
            self._turn = (start, angle + rotated)
        else:
            self._end_turn(last["time"])

    def _end_turn(self, time: float) -> None:
        """Trace the turn on the spot that ended at ``time``, if one was under way."""
        if self._turn is not None:
            start, angle = self._turn
            self._turn = None
            self.trace.emit("turn", 0, time, since=round(start, 6), angle=round(angle, 6))

    def run(self, goal: str, seed: int, time_limit: float = 1800.0, measure_ticks: bool = False,
            transform: str = "none") -> RunResult:
        """Achieve ``goal`` (a goal term as text); returns when it ended or the simulated
        clock reached ``time_limit`` (absolute, in the simulator's seconds). ``transform``
        selects the transformation rules the plans are rewritten by: ``none`` (the plans
        as the library states them), ``default`` or names separated by commas. The result
        speaks of this run only, even when the simulator or the trace served others."""
        self.kb.once(queries.RESET)
        self.kb.once(queries.WORLD, {"F": str(self.sim.world.path.resolve())})
        transformations = [str(n) for n in self.kb.once(queries.TRANSFORM, {"T": transform})["N"]]
        self._last_state = {}
        self._untold = {}
        self.odometer.update({k: 0.0 for k in self.odometer})
        self._turn = None
        self.interpreter.failures_reported = 0
        self.tick_seconds.clear()
        first_event = len(self.trace.events)
        started = self.sim.time
        if not self.kb.holds(queries.PLAN_CHECK):   # a bad clause raises with its file and line
            raise KBError("plan_check failed without naming a clause")
        self.kb.once(queries.CONNECT, {"O": self.sim.geometry()})
        ctx = Context(trace=self.trace, make=self.interpreter, time=self.sim.time)
        root: Task = self.interpreter({"op": "achieve", "goal": goal}, None)
        wall0 = wallclock.perf_counter()
        step0 = self.sim.step_seconds
        ticks = 0
        self.kb.before_query = self._tell_robot_state
        try:
            self._update_robot_state()
            self.perceive_now()
            while True:
                t0 = wallclock.perf_counter() if measure_ticks else 0.0
                robot0 = self._robot_seconds()
                ctx.time = self.sim.time
                ctx.tick = ticks
                self._update_robot_state()
                if self.sim.time >= self._next_percept:
                    self.perceive_now()
                status = root.tick(ctx)
                if measure_ticks:
                    robot = self._robot_seconds() - robot0
                    self.tick_seconds.append(wallclock.perf_counter() - t0 - robot)
                if status.ended:
                    break
                if self.sim.time >= time_limit:
                    root.stop(ctx)
                    break
                self.sim.step(self.steps_per_tick)
                ticks += 1
        finally:
            self.kb.before_query = None
            self._end_turn(self._last_state.get("time", self.sim.time))
            self._tell_robot_state()
            self.kb.once(queries.DISCONNECT)
        wall = wallclock.perf_counter() - wall0
        success = root.status is TaskStatus.SUCCEEDED
        events = self.trace.events[first_event:]
        return RunResult(goal=goal, seed=seed, success=success, sim_time_s=self.sim.time,
                         wall_time_s=wall, step_time_s=self.sim.step_seconds - step0, ticks=ticks,
                         failure=root.failure.to_dict() if root.failure else None,
                         transformations=transformations,
                         failures=failure_summary(events),
                         injected_faults=[{"kind": f.kind, "time": round(f.time, 3), "detail": f.detail}
                                          for f in self.sim.injected_faults() if f.time >= started],
                         statistics={name: s.as_dict() for name, s in
                                     execution_statistics(events, self.kb.basic_goals).items()},
                         odometry={"base_m": round(self.odometer["base"], 3),
                                   "turn_deg": round(math.degrees(self.odometer["turn"]), 3),
                                   "rotation_deg": round(math.degrees(self.odometer["rotation"]), 3),
                                   "left_m": round(self.odometer["left"], 3),
                                   "right_m": round(self.odometer["right"], 3)})


def robot_state_dict(state: Any) -> dict[str, Any]:
    """What the beliefs keep of the robot's own state each tick, to a tenth of a
    millimetre (and radian), so that a robot at rest sends no change."""
    return {"time": round(state.time, 6),
            "base": [round(state.base.x, 4), round(state.base.y, 4), round(state.base.yaw, 4)],
            "moving": state.base_moving,
            "hand_positions": {arm: [round(v, 4) for v in pos] for arm, pos in state.hands.items()},
            "idle": dict(state.idle),
            "wrist": {arm: round(joints[-1], 4) for arm, joints in state.joints.items()},
            "touch": {hand: list(t) for hand, t in state.touch.items()},
            "wet": dict(state.wet)}
