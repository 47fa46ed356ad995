"""The cyclic garbage collector, kept off what a process holds for good.

Grading allocates many short-lived containers (decoded results, gradebook rows, and above all
figures, each a web of reference cycles), and each collection of the oldest generation walks
the whole heap: the imported grader, nbgrader, SQLAlchemy, NumPy, matplotlib. In a worker
that was a quarter of a picture's time. :func:`gc.freeze` moves what exists into a
permanent generation the collector skips, so a collection costs what the last task made.

Only the kit's own worker processes are frozen: in the coordinator freezing made no
measurable difference, and someone else's process is left as it is.
"""

from __future__ import annotations

import gc

__all__ = ["freeze_for_good"]


def freeze_for_good() -> None:
    """Collect once, then keep everything alive now out of later collections, for the life of
    the process: for a worker process after its warm-up, whose imports stay to the end."""
    gc.collect()
    gc.freeze()
