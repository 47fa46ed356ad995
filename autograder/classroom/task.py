"""One grading task: a submission's bytes in, plain data out.

A task carries the notebook's content, not its path, so any worker can run it: a process of the
local pool or a Dask worker on another machine that cannot see the course directory. The worker
grades it with :func:`autograder.grade.grade_file` (so the student's code runs confined, on that
worker) and, when asked, draws the comparison pictures; what comes back is JSON text and PNG bytes,
never a pickled object made from student code.
"""

from __future__ import annotations

import contextlib
import os
import resource
import signal
import tempfile
import threading
import time
import traceback
from dataclasses import asdict, dataclass, field
from pathlib import Path

#: Seconds of CPU time the grader's own process may spend on one submission (reading it,
#: comparisons, diagnosis, pictures), beside the confined child's own limits. The kit's
#: heaviest honest submission needs well under a second.
PARENT_CPU_SECONDS = 60.0
#: Bytes by which the grader's own process may grow while grading one submission.
PARENT_MEMORY_BYTES = 2 << 30


class BudgetExceeded(BaseException):
    """The grader's own work on one submission went over :func:`parent_budget`.

    A ``BaseException``, as ``KeyboardInterrupt`` is: the grader's many ``except Exception``
    guards (a picture that cannot be drawn, a question whose judging fails) must not swallow it.
    """


@contextlib.contextmanager
def parent_budget(cpu_seconds: float = PARENT_CPU_SECONDS,
                  memory_bytes: int = PARENT_MEMORY_BYTES):
    """Bound this process's own CPU time and growth while one submission is graded.

    CPU time is counted by ``ITIMER_VIRTUAL`` (this process's user time only: the confined
    children, and time spent waiting for them, do not count) and ends the work with
    :class:`BudgetExceeded`; memory by a soft ``RLIMIT_AS`` of the current size plus
    ``memory_bytes`` (the hard limit is left alone, and both are restored after), where
    :class:`MemoryError` ends it. Both need the main thread (a Dask worker's tasks run in other
    threads and get neither; their sandboxes are still limited).
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def over(signum, frame):
        raise BudgetExceeded(f"more than {cpu_seconds:g} s of the grader's CPU time")

    previous_handler = signal.signal(signal.SIGVTALRM, over)
    signal.setitimer(signal.ITIMER_VIRTUAL, cpu_seconds)
    previous_limit = resource.getrlimit(resource.RLIMIT_AS)
    try:
        with open("/proc/self/statm") as handle:
            size = int(handle.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
        soft = size + memory_bytes
        hard = previous_limit[1]
        if hard == resource.RLIM_INFINITY or soft < hard:
            resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    except (OSError, ValueError):
        pass   # no /proc (not Linux): the CPU budget still holds
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_VIRTUAL, 0)
        signal.signal(signal.SIGVTALRM, previous_handler)
        resource.setrlimit(resource.RLIMIT_AS, previous_limit)


@dataclass(frozen=True)
class GradeTask:
    """What a worker needs to grade one submission.

    Attributes
    ----------
    student, assignment : str
    filename : str
        The notebook's file name (``<assignment>.ipynb``); the suffix tells the grader its kind.
    content : bytes
        The file's bytes, exactly as handed in.
    seed : int or None
        The hidden random cases' seed, as for ``python -m autograder grade --seed``.
    figures : bool
        Whether to draw the comparison pictures for the feedback page (of the functions that
        lost credit, see :func:`autograder.student.plots.pictured`).
    refused : str or None
        Why the hand-in was not read (a symbolic link, not a regular file, over the size cap):
        it is not run, and scores 0 with this reason.
    libraries : {"report", "forbid"}
        The assignment's library policy (:mod:`autograder.libraries`).
    only : str or None
        Grade this one function only (``grade-class --regrade --function``).
    """

    student: str
    assignment: str
    filename: str
    content: bytes
    seed: int | None = None
    figures: bool = False
    refused: str | None = None
    libraries: str = "report"
    only: str | None = None

    @property
    def key(self) -> tuple[str, str]:
        return self.student, self.assignment


@dataclass(frozen=True)
class TaskOutcome:
    """What came back from a worker.

    Attributes
    ----------
    student, assignment : str
    result_json : str or None
        The :class:`~autograder.student.report.AssignmentResult` as JSON
        (:func:`~autograder.student.report.result_to_json`), with the values of its failed
        cases only (:func:`~autograder.student.report.without_passed_values`); ``None`` when
        grading itself failed (see ``failure``).
    figures : dict of str to bytes
        Function name -> PNG bytes of its comparison picture.
    failure : str or None
        The grader's own error, if it raised (a bug in the kit, never the student's doing).
    seconds : float
        Wall time the worker spent.
    phases : dict of str to float
        Of ``seconds``: ``"grade"`` (the confined run, comparisons and diagnosis) and
        ``"pictures"`` (drawing and PNG encoding), for the benchmark's profile.
    """

    student: str
    assignment: str
    result_json: str | None
    figures: dict
    failure: str | None
    seconds: float
    phases: dict = field(default_factory=dict)

    @property
    def key(self) -> tuple[str, str]:
        return self.student, self.assignment


def run_task(task: GradeTask) -> TaskOutcome:
    """Grade one submission; never raises (a grader failure comes back as ``failure``).

    The grader's own work on it runs within :func:`parent_budget`: a submission that makes it
    too slow or too large scores 0 with the reason (pictures over the budget are left out).
    """
    from ..grade import grade_file, unread_result
    from ..sandbox import start_fork_server
    from ..student.report import result_to_json, without_passed_values

    started = time.monotonic()
    figures: dict[str, bytes] = {}
    phases: dict[str, float] = {}
    try:
        if task.refused is not None:
            result = unread_result(task.assignment, task.refused, task.seed)
            return TaskOutcome(task.student, task.assignment, result_to_json(result), {}, None,
                               time.monotonic() - started, phases)
        # One warm, confined sandbox per worker process (pool or Dask) forks each
        # submission's child; it is restarted if it died, and None where it cannot run.
        start_fork_server()
        result = None
        try:
            with parent_budget(PARENT_CPU_SECONDS, PARENT_MEMORY_BYTES):
                with tempfile.TemporaryDirectory(prefix="grade-class-") as scratch:
                    path = Path(scratch) / Path(task.filename).name
                    path.write_bytes(task.content)
                    result = grade_file(path, task.assignment, seed=task.seed,
                                        libraries=task.libraries, only=task.only)
                phases["grade"] = time.monotonic() - started
                if task.figures:
                    drawing = time.monotonic()
                    from ..student.plots import draw

                    figures = draw(result)
                    phases["pictures"] = time.monotonic() - drawing
        except (BudgetExceeded, MemoryError) as over:
            why = str(over) if isinstance(over, BudgetExceeded) else (
                f"more than {PARENT_MEMORY_BYTES >> 20} MB of the grader's memory")
            figures = {}
            if result is None:
                result = unread_result(task.assignment, why, task.seed)
                result.notes = [f"The grader stopped working on this hand-in: it needed {why}. "
                                "It scores 0; ask your instructor."]
            else:
                result.notes.append(f"The pictures were left out: drawing them needed {why}.")
        # The pictures are drawn: what is sent on keeps the values of the failed cases only.
        return TaskOutcome(task.student, task.assignment,
                           result_to_json(without_passed_values(result)), figures, None,
                           time.monotonic() - started, phases)
    except Exception:  # noqa: BLE001 - the batch goes on; the instructor reads the traceback
        return TaskOutcome(task.student, task.assignment, None, figures,
                           traceback.format_exc(limit=8), time.monotonic() - started, phases)


def run_task_plain(task: GradeTask) -> dict:
    """:func:`run_task` returning a dict of str, bytes and numbers (what a Dask worker sends)."""
    return asdict(run_task(task))


def outcome_from_plain(data: dict) -> TaskOutcome:
    return TaskOutcome(**data)


def warm_up() -> None:
    """Import the grader and its pictures, and start the fork server, once per worker process,
    before the first task."""
    from ..imports import without_iri_grammars

    without_iri_grammars()
    import matplotlib

    matplotlib.use("Agg")
    from .. import grade  # noqa: F401
    from ..sandbox import start_fork_server
    from ..student import plots  # noqa: F401

    start_fork_server()
