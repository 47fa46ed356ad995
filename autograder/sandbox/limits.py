"""How much a submission may use, and the resource limits that enforce it in the child."""

from __future__ import annotations

import math
import os
import resource
from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """Budgets of one submission's run.

    Attributes
    ----------
    cpu_seconds : float
        ``RLIMIT_CPU`` of each child process (each relaunch gets a fresh budget).
    wall_seconds : float
        The whole submission, all relaunches included; what is not done by then times out.
    cell_seconds : float
        One notebook cell, or the body of a ``.py`` module.
    call_seconds : float
        One call of a student function (encoding its answer included).
    memory_bytes : int
        ``RLIMIT_AS``: address space of the child.
    processes : int
        ``RLIMIT_NPROC``: processes and threads of the sandbox's user.
    file_bytes : int
        ``RLIMIT_FSIZE``: the largest file the child may write.
    output_bytes : int
        Stdout and stderr kept; the rest is drained and dropped.
    value_bytes : int
        The largest encoded answer of one call; a larger one is a ``"bad-value"``.
    tmp_bytes : int
        Size of the child's private ``/tmp`` (a tmpfs) under bubblewrap.
    """

    cpu_seconds: float = 10.0
    wall_seconds: float = 30.0
    cell_seconds: float = 5.0
    call_seconds: float = 2.0
    memory_bytes: int = 1 << 30
    processes: int = 16
    file_bytes: int = 8 << 20
    output_bytes: int = 64 << 10
    value_bytes: int = 1 << 20
    tmp_bytes: int = 32 << 20

    @property
    def results_bytes(self) -> int:
        """The most the parent reads of a results file: every answer at its cap, bounded."""
        return max(self.file_bytes, 1 << 20)


#: Open files of the child (NumPy needs a few dozen while importing).
OPEN_FILES = 256


def apply_rlimits(limits: Limits, *, processes: int | None = None) -> None:
    """Set the resource limits of the calling process (meant for the pre-exec step).

    Parameters
    ----------
    limits : Limits
    processes : int, optional
        ``RLIMIT_NPROC`` to use instead of ``limits.processes`` (when the sandbox shares the
        grader's uid, its budget must include the processes that uid already runs).
    """
    cpu = max(1, math.ceil(limits.cpu_seconds))
    # The soft limit sends SIGXCPU (fatal unless ignored); the hard one, a second later, SIGKILL.
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    resource.setrlimit(resource.RLIMIT_AS, (limits.memory_bytes, limits.memory_bytes))
    nproc = limits.processes if processes is None else processes
    resource.setrlimit(resource.RLIMIT_NPROC, (nproc, nproc))
    resource.setrlimit(resource.RLIMIT_FSIZE, (limits.file_bytes, limits.file_bytes))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    resource.setrlimit(resource.RLIMIT_NOFILE, (OPEN_FILES, OPEN_FILES))
    os.umask(0o022)
