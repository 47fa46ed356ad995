"""The cyclic garbage collector, kept off what a process holds for good.

Grading allocates many short-lived containers (decoded results, gradebook rows, and above all
figures, each a web of reference cycles), and each collection of the oldest generation walks
the whole heap: the imported grader, nbgrader, SQLAlchemy, NumPy, matplotlib. In a worker
that was a quarter of a picture's time. :func:`gc.freeze` moves what exists into a
permanent generation the collector skips, so a collection costs what the last task made.
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

__all__ = ["freeze_for_good", "frozen_while"]


def freeze_for_good() -> None:
    """Collect once, then keep everything alive now out of later collections, for the life of
    the process: for a worker process after its warm-up, whose imports stay to the end."""
    gc.collect()
    gc.freeze()


@contextlib.contextmanager
def frozen_while() -> Iterator[None]:
    """Keep what exists on entry out of collections until exit (the grading loop of a process
    that goes on afterwards, such as a caller of :func:`~autograder.classroom.cli.grade_class`).

    On exit the frozen objects go back to the oldest generation, so what died meanwhile is
    collected as usual. A process that froze objects itself (a fork server) is left as it is:
    unfreezing would undo its freeze too.
    """
    if gc.get_freeze_count():
        yield
        return
    gc.freeze()
    try:
        yield
    finally:
        gc.unfreeze()
