"""A grading worker's memory over many submissions, for ``python -m autograder bench``.

One process is started as ``grade-class`` starts a local pool worker (forked, warmed up by
:func:`autograder.classroom.task.warm_up`, with its own fork server) and grades the same
submissions over and over, one task after another, exactly as a pool worker runs them
(:func:`autograder.classroom.task.run_task`). After each it reads its own resident set size from
``/proc/self/status``; what comes back is the peak (``VmHWM``) and the size after each
submission, from which :class:`MemoryReport` says how much the worker grew once it was warm.
"""

from __future__ import annotations

import multiprocessing
import os
from dataclasses import dataclass
from pathlib import Path

#: Of the submissions graded, the first this fraction warm the worker up (imports, caches of
#: the case tables, matplotlib's fonts); growth is counted from the end of them.
WARM_FRACTION = 0.1


@dataclass(frozen=True)
class MemoryReport:
    """What :func:`worker_memory` measured.

    Attributes
    ----------
    submissions : int
        Submissions graded by the one worker.
    peak : int
        The worker's peak resident set size, in bytes (``VmHWM``).
    warm : int
        Its resident set size once warm (after :data:`WARM_FRACTION` of the submissions).
    final : int
        Its resident set size after the last submission.
    failures : int
        Submissions whose grading itself failed (a bug of the kit's; 0 expected).
    """

    submissions: int
    peak: int
    warm: int
    final: int
    failures: int

    @property
    def growth(self) -> int:
        """Bytes the worker grew from warm to the end."""
        return self.final - self.warm


def status_bytes(field: str, path: str = "/proc/self/status") -> int:
    """A size field of ``/proc/<pid>/status`` (``VmRSS``, ``VmHWM``) in bytes; 0 without it."""
    try:
        with open(path, "rb") as handle:
            for line in handle:
                if line.startswith(field.encode() + b":"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def submission_tasks(course: Path, figures: bool) -> list:
    """One :class:`~autograder.classroom.task.GradeTask` per handed-in notebook of ``course``."""
    from .classroom.task import GradeTask

    tasks = []
    for notebook in sorted(Path(course, "submitted").glob("*/*/*.ipynb")):
        assignment, student = notebook.parent.name, notebook.parent.parent.name
        tasks.append(GradeTask(student, assignment, notebook.name, notebook.read_bytes(),
                               figures=figures))
    return tasks


def _grade_many(tasks: list, submissions: int, sender) -> None:
    """In the measured process: warm up, grade ``submissions`` tasks, send the sizes back."""
    from .classroom.runner import _worker_start
    from .classroom.task import run_task

    _worker_start(os.getppid())        # as a pool worker starts
    sizes, failures = [], 0
    for index in range(submissions):
        outcome = run_task(tasks[index % len(tasks)])
        failures += outcome.failure is not None
        sizes.append(status_bytes("VmRSS"))
    sender.send((sizes, status_bytes("VmHWM"), failures))
    sender.close()


def worker_memory(tasks: list, submissions: int) -> MemoryReport:
    """Grade ``submissions`` of ``tasks`` (cycled) in one fresh worker process; its memory.

    Raises
    ------
    RuntimeError
        If the worker died before it reported.
    """
    if not tasks or submissions < 1:
        raise ValueError("nothing to grade")
    context = multiprocessing.get_context("fork" if os.name == "posix" else "spawn")
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=_grade_many, args=(tasks, submissions, sender),
                              name="rotkit-memory-worker")
    process.start()
    sender.close()
    try:
        sizes, peak, failures = receiver.recv()
    except EOFError:
        raise RuntimeError(f"the measured worker died (exit code {process.exitcode})") from None
    finally:
        process.join()
    warm = sizes[max(0, int(len(sizes) * WARM_FRACTION) - 1)]
    return MemoryReport(submissions, peak, warm, sizes[-1], failures)
