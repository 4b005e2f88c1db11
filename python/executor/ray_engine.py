"""Trials as Ray tasks: the same trials as the local pool, on a Ray cluster or a local Ray.

Each of ``jobs`` Ray actors (one CPU each) holds a ``TrialRunner``, so it loads the
knowledge base once and serves trial after trial, as a worker of the local pool does.
An actor whose trial crashed is killed and replaced; an actor that died is recorded as
a crashed trial. Every node of a cluster needs this project set up where the driver
has it (``make setup``); the actors find SWI-Prolog through ``.deps/swipl.path``.

Ray is imported only here, and only when ``--engine ray`` is asked for.
"""
from __future__ import annotations

import socket
import time
from collections import deque
from typing import Any, Iterable, Iterator

from .trials import TrialConfig, TrialRunner, crash_record
from .usage import UsageError

CONNECT_TIMEOUT = 5.0    # seconds to reach a cluster's address before giving up


def check_reachable(address: str) -> None:
    """Raise UsageError unless something listens at ``address`` (HOST:PORT, optionally
    ray://HOST:PORT); 'auto' is left to Ray, which finds a cluster on this machine."""
    if address == "auto":
        return
    host, _, port = address.split("://", 1)[-1].rpartition(":")
    if not host or not port.isdigit():
        raise UsageError(f"--address {address!r}: expected HOST:PORT, e.g. 10.0.0.5:6379, or 'auto'")
    try:
        socket.create_connection((host, int(port)), timeout=CONNECT_TIMEOUT).close()
    except OSError as error:
        raise UsageError(f"no Ray cluster reachable at {address}: {error.strerror or error}") from None


class TrialActor:
    """A Ray actor's state: the trial runner of its process."""

    def __init__(self, config: TrialConfig) -> None:
        self.runner = TrialRunner(config)

    def run(self, seed: int) -> dict[str, Any]:
        return self.runner.run(seed)


class RayEngine:
    """Runs trials on ``jobs`` Ray actors; ``address`` names a running cluster, else a
    local Ray with ``jobs`` CPUs is started and shut down with the engine. ``jobs`` None
    on a cluster: one actor per CPU of the cluster."""

    def __init__(self, config: TrialConfig, jobs: int | None, address: str | None = None) -> None:
        if jobs is not None and jobs < 1:
            raise ValueError(f"jobs must be at least 1, not {jobs}")
        self.config = config
        self.jobs = jobs
        self.address = address
        self._ray: Any = None
        self._actor: Any = None
        self._actors: list[Any] = []

    def __enter__(self) -> RayEngine:
        import ray
        if self.address is not None:
            check_reachable(self.address)
        options: dict[str, Any] = {"logging_level": "ERROR", "log_to_driver": False,
                                   "include_dashboard": False}
        try:
            if self.address is not None:
                ray.init(address=self.address, **options)
            else:
                ray.init(num_cpus=self.jobs, **options)
        except ConnectionError as error:
            raise UsageError(f"cannot connect to a Ray cluster at {self.address}: {error}") from None
        self._ray = ray
        if self.jobs is None:
            self.jobs = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self._actor = ray.remote(num_cpus=1, max_restarts=0)(TrialActor)
        return self

    def __exit__(self, *_: Any) -> None:
        for actor in self._actors:
            self._ray.kill(actor)
        self._actors.clear()
        self._ray.shutdown()

    def run(self, seeds: Iterable[int]) -> Iterator[dict[str, Any]]:
        """The record of each trial, in the order they finish."""
        ray = self._ray
        pending = deque(seeds)
        idle: list[Any] = []
        running: dict[Any, tuple[Any, int, float]] = {}
        while pending or running:
            while pending and len(running) < self.jobs:
                actor = idle.pop() if idle else self._new_actor()
                seed = pending.popleft()
                running[actor.run.remote(seed)] = (actor, seed, time.perf_counter())
            done, _ = ray.wait(list(running), num_returns=1)
            for ref in done:
                actor, seed, started = running.pop(ref)
                try:
                    record = ray.get(ref)
                except ray.exceptions.RayError as error:
                    record = crash_record(self.config.goal, seed, "the Ray actor died: " + str(error).strip().splitlines()[0],
                                          time.perf_counter() - started)
                if "error" in record:
                    ray.kill(actor)
                    self._actors.remove(actor)
                else:
                    idle.append(actor)
                yield record

    def _new_actor(self) -> Any:
        actor = self._actor.remote(self.config)
        self._actors.append(actor)
        return actor
