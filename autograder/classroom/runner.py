"""Running grading tasks: a local process pool by default, a Dask cluster on request.

Both runners take the tasks lazily and keep only a few in flight per worker, so a class of
thousands never sits in memory at once, and both yield outcomes in the order they finish. A
worker that dies takes only the tasks it held: they come back as failures, and the rest of the
batch goes on.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from ..heap import freeze_for_good
from .task import GradeTask, TaskOutcome, outcome_from_plain, run_task, run_task_plain, warm_up

#: Tasks kept queued per worker, so a worker never waits for the parent to hand it the next one.
IN_FLIGHT_PER_WORKER = 2


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


def _failed(task: GradeTask, why: str) -> TaskOutcome:
    return TaskOutcome(task.student, task.assignment, None, {}, why, 0.0)


def _die_with_parent() -> None:
    """Ask the kernel to SIGKILL this process when the process that started it dies.

    Run first in each pool worker, so that ``kill -9`` of ``grade-class`` leaves no worker
    behind (a worker's fork server and sandboxes end with the worker). Linux only; elsewhere a
    no-op.
    """
    import ctypes
    import signal

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        pr_set_pdeathsig = 1
        libc.prctl(pr_set_pdeathsig, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return


def _worker_start(parent: int) -> None:
    """A pool worker's initializer: die with the coordinator, warm up, and keep what the warm-up
    imported out of later garbage collections (it stays to the worker's end; see
    :mod:`autograder.heap`). A process of someone else's, a Dask worker or the caller of a
    one-worker run, is not frozen."""
    _die_with_parent()
    if os.getppid() != parent:   # the coordinator died before prctl took effect
        os._exit(1)
    warm_up()
    freeze_for_good()


def _started() -> int:
    """The first task of a :class:`LocalPool`: makes the pool start its workers now."""
    return os.getpid()


class LocalPool:
    """Local worker processes, started as soon as this is made, that grade tasks.

    Starting the workers is most of a small run's wait: each imports the grader and starts its
    fork server (about two seconds of one core). Making the pool before the coordinator opens
    the gradebook lets the two overlap. With one worker the tasks run in this process, one
    after another (each student's code still runs confined in its own child).

    Parameters
    ----------
    workers : int
        Processes to grade on.

    Notes
    -----
    Use it as a context manager, or call :meth:`close`. A pool that never graded is closed
    without waiting for its workers to finish warming up.
    """

    def __init__(self, workers: int):
        self.workers = workers
        self._used = False
        self._context = multiprocessing.get_context("fork" if os.name == "posix" else "spawn")
        self._executor = self._start() if workers > 1 else None

    def _start(self) -> ProcessPoolExecutor:
        executor = ProcessPoolExecutor(self.workers, mp_context=self._context,
                                       initializer=_worker_start, initargs=(os.getpid(),))
        # Under "fork" the first task launches every worker, each running the initializer.
        executor.submit(_started)
        return executor

    def __enter__(self) -> "LocalPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        if self._executor is not None:
            self._executor.shutdown(wait=self._used, cancel_futures=True)
            self._executor = None

    def run(self, tasks: Iterable[GradeTask]) -> Iterator[TaskOutcome]:
        """Grade ``tasks``; yields each outcome as it finishes."""
        self._used = True
        if self._executor is None:
            warm_up()
            for task in tasks:
                yield run_task(task)
            return
        pending = iter(tasks)
        running = {}
        while True:
            while len(running) < self.workers * IN_FLIGHT_PER_WORKER:
                task = next(pending, None)
                if task is None:
                    break
                running[self._executor.submit(run_task, task)] = task
            if not running:
                return
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            broken = False
            for future in done:
                task = running.pop(future)
                try:
                    yield future.result()
                except BrokenProcessPool:
                    broken = True
                    yield _failed(task, "the grading worker process died")
            if broken:
                # Every task the dead pool still held is lost with it: report them, start afresh.
                for task in running.values():
                    yield _failed(task, "the grading worker process died")
                running.clear()
                self._executor.shutdown(wait=False, cancel_futures=True)
                self._executor = self._start()


def run_dask(tasks: Iterable[GradeTask], address: str) -> Iterator[TaskOutcome]:
    """Run ``tasks`` on the Dask cluster whose scheduler is at ``address``.

    Each worker grades with its own confinement and returns plain data (a dict of strings,
    bytes and numbers); the outcome is rebuilt here.
    """
    from distributed import Client, as_completed

    with Client(address, timeout="30s") as client:
        client.run(warm_up)
        slots = max(1, sum(client.nthreads().values())) * IN_FLIGHT_PER_WORKER
        pending = iter(tasks)
        held: dict = {}
        queue = as_completed()
        for task in pending:
            future = client.submit(run_task_plain, task, pure=False)
            held[future.key] = task
            queue.add(future)
            if len(held) >= slots:
                break
        for future in queue:
            task = held.pop(future.key)
            try:
                yield outcome_from_plain(future.result())
            except Exception as error:  # noqa: BLE001 - a lost worker costs its task only
                yield _failed(task, f"the Dask task failed: {error!r}")
            future.release()
            task = next(pending, None)
            if task is not None:
                nxt = client.submit(run_task_plain, task, pure=False)
                held[nxt.key] = task
                queue.add(nxt)
