"""The local pool: trials in N worker processes, each with its own SWI-Prolog and
PyBullet, records yielded as trials finish.

Workers are started with ``spawn``: a fresh interpreter each, so that no SWI-Prolog
embedded in the parent (with its threads and open streams) is forked into them. A
worker loads the knowledge base once and serves trial after trial. A trial that raises
comes back as a crash record and its worker exits; a worker that dies (a crash in the
physics engine, a kill) is seen by its process sentinel, its trial recorded as crashed,
and a new worker takes the next seed. Workers ignore Ctrl-C (the parent stops them) and
exit on their own when the parent is gone. Each worker's numerical libraries run one
thread (unless the caller's environment says otherwise): the pool's parallelism is its
workers, and a BLAS thread per core in every worker would contend with the other
workers for the same cores.
"""
from __future__ import annotations

import contextlib
import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections import deque
from multiprocessing.connection import Connection, wait
from typing import Any, Iterable, Iterator

from .trials import TrialConfig, TrialRunner, crash_record

STOP_TIMEOUT = 5.0      # seconds a worker gets to finish before it is terminated
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


@contextlib.contextmanager
def _one_thread_each() -> Iterator[None]:
    """The environment a worker is started with: one thread for each numerical library
    the caller has not set, the caller's environment as it was afterwards."""
    unset = [name for name in THREAD_VARIABLES if name not in os.environ]
    for name in unset:
        os.environ[name] = "1"
    try:
        yield
    finally:
        for name in unset:
            os.environ.pop(name, None)


PR_SET_PDEATHSIG = 1   # prctl(2): the signal a process gets when its parent dies


def _exit_with_parent(parent: int) -> None:
    """Exit this worker when its parent is gone (a killed batch leaves no workers
    behind that go on simulating): on Linux the kernel kills it with its parent
    (prctl PR_SET_PDEATHSIG), which no long call holding the interpreter delays;
    elsewhere a thread looks for the parent twice a second."""
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0:
            if os.getppid() != parent:      # the parent died before the call
                os._exit(1)
            return

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(0.5)
        os._exit(1)
    threading.Thread(target=watch, daemon=True).start()


def _serve(conn: Connection, config: TrialConfig, parent: int) -> None:
    """A worker's life: trials by seed until told to stop, or one has crashed."""
    os.dup2(2, 1)   # what the physics engine prints goes to stderr, not the batch's output
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _exit_with_parent(parent)
    runner = TrialRunner(config)
    while True:
        try:
            seed = conn.recv()
        except EOFError:
            return
        if seed is None:
            return
        record = runner.run(seed)
        try:
            conn.send(record)
        except OSError:
            return
        if "error" in record:
            return


class _Worker:
    """A worker process, its end of the pipe, and the seed it runs, if any."""

    def __init__(self, context: Any, config: TrialConfig) -> None:
        self.conn, child = context.Pipe()
        self.process = context.Process(target=_serve, args=(child, config, os.getpid()), daemon=True)
        with _one_thread_each():
            self.process.start()
        child.close()
        self.seed: int | None = None
        self.started = 0.0

    def assign(self, seed: int) -> None:
        self.seed = seed
        self.started = time.perf_counter()
        self.conn.send(seed)

    def collect(self, goal: str) -> dict[str, Any] | None:
        """The record of its trial when it has one or has died, else None."""
        if self.conn.poll():
            try:
                return self.conn.recv()
            except (EOFError, OSError):   # the worker died with its pipe open
                pass
        elif self.process.is_alive():
            return None
        self.process.join()
        code = self.process.exitcode
        how = f"killed by {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit code {code}"
        return crash_record(goal, int(self.seed), f"the worker process died ({how})",
                            time.perf_counter() - self.started)

    def stop(self, graceful: bool) -> None:
        if graceful and self.process.is_alive():
            try:
                self.conn.send(None)
            except OSError:
                pass
            self.process.join(STOP_TIMEOUT)
        if self.process.is_alive():
            self.process.terminate()
        self.process.join()
        self.conn.close()


class LocalPool:
    """Runs trials in ``jobs`` worker processes on this machine.

    Use as a context manager: leaving it stops the workers, at once when it is left by
    an exception (Ctrl-C), after their current trial otherwise."""

    def __init__(self, config: TrialConfig, jobs: int) -> None:
        if jobs < 1:
            raise ValueError(f"jobs must be at least 1, not {jobs}")
        self.config = config
        self.jobs = jobs
        self._context = multiprocessing.get_context("spawn")
        self._workers: list[_Worker] = []

    def __enter__(self) -> LocalPool:
        return self

    def __exit__(self, exc_type: Any, *_: Any) -> None:
        for worker in self._workers:
            worker.stop(graceful=exc_type is None)
        self._workers.clear()

    def worker_pids(self) -> list[int]:
        """The process ids of the workers alive now."""
        return [w.process.pid for w in self._workers if w.process.is_alive()]

    def run(self, seeds: Iterable[int]) -> Iterator[dict[str, Any]]:
        """The record of each trial, in the order they finish."""
        pending = deque(seeds)
        idle: list[_Worker] = []
        busy: list[_Worker] = []
        while pending or busy:
            while pending and len(busy) < self.jobs:
                worker = idle.pop() if idle else self._start()
                worker.assign(pending.popleft())
                busy.append(worker)
            wait([w.conn for w in busy] + [w.process.sentinel for w in busy])
            for worker in list(busy):
                record = worker.collect(self.config.goal)
                if record is None:
                    continue
                busy.remove(worker)
                if "error" in record:
                    worker.stop(graceful=False)
                    self._workers.remove(worker)
                else:
                    idle.append(worker)
                yield record

    def _start(self) -> _Worker:
        worker = _Worker(self._context, self.config)
        self._workers.append(worker)
        return worker
