"""What goes into the sandbox (calls) and what comes out (outcomes, cell reports, the run)."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

#: Outcomes of one call.
CALL_STATUSES = ("ok", "raised", "timeout", "crash", "missing", "bad-value")
#: The libraries whose use during a call the child reports (``child.LIBRARIES`` names them
#: by module): SciPy's rotations, transforms3d, pytransform3d, numpy-quaternion and Shapely.
LIBRARIES = ("scipy.spatial.transform", "transforms3d", "pytransform3d", "quaternion", "shapely")
#: Reported in place of a library when the child's tracking was switched off during the call
#: (the submission replaced or removed the trace function): what ran is unknown.
UNTRACKED = "untracked"


@dataclass(frozen=True)
class Call:
    """One call of a student function.

    Attributes
    ----------
    case_id : str
        Unique within a run, e.g. ``"clip_line/through-corner"``.
    function : str
        Name of the function in the submission's namespace.
    args, kwargs
        Plain data: int, float (nan and inf included), bool, None, str, list, tuple, set, dict
        and NumPy arrays of numeric or boolean dtype.
    variable : bool
        Read ``function`` as a module-level variable instead of calling it (the concept
        questions' answers, e.g. ``GIMBAL_LOCK_AXES``); ``args`` and ``kwargs`` are unused.
    """

    case_id: str
    function: str
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    variable: bool = False

    @functools.cached_property
    def job_json(self) -> str:
        """This call as the child's job file lists it: JSON text, the arguments in the wire's
        tagged form.

        Made once per ``Call`` object. The grader sends the same calls (an assignment's cases
        for one seed) to every submission, so it keeps them and encodes each once, not once
        per hand-in. A call's arguments are not changed after it is made.
        """
        import json

        from ..student import wire

        return json.dumps({"case_id": self.case_id, "function": self.function,
                           "args": wire.encode(tuple(self.args)),
                           "kwargs": wire.encode(dict(self.kwargs)),
                           "variable": bool(self.variable)}, allow_nan=False)


@dataclass
class CallOutcome:
    """What one call gave.

    Attributes
    ----------
    case_id : str
    status : str
        One of :data:`CALL_STATUSES`: ``"ok"`` (``value`` holds the answer), ``"raised"``
        (``exception`` names it), ``"timeout"``, ``"crash"`` (the child died during the call),
        ``"missing"`` (no such function), ``"bad-value"`` (an answer that is not plain data).
    value : Any
        The decoded answer: NumPy arrays (numeric or boolean dtypes), NumPy scalars, tuples,
        lists, dicts, int, float, complex, bool, str or None.
    exception : str or None
        The nearest *builtin* exception class of what was raised (a student class named
        ``ValueError`` that does not derive from ``ValueError`` is reported by its builtin base).
    message : str
        The exception message, or what went wrong; capped.
    libraries : tuple of str
        The :data:`LIBRARIES` whose functions ran during the call, sorted, with
        :data:`UNTRACKED` when the child could not tell; ``()`` when none ran.
    """

    case_id: str
    status: str
    value: Any = None
    exception: str | None = None
    message: str = ""
    libraries: tuple = ()


@dataclass
class CellReport:
    """Whether one cell (or a module's body) ran.

    ``message`` is e.g. ``"NameError: name 'x' is not defined (cell 3, line 2)"`` or
    ``"timed out after 5 s"``.
    """

    label: str
    ok: bool
    message: str = ""


@dataclass
class SandboxRun:
    """Everything a run of one program gave.

    Attributes
    ----------
    outcomes : dict of str to CallOutcome
        One per call, always.
    cells : list of CellReport
        One per cell of the program, in order.
    stdout : str
        The child's stdout and stderr together, capped, with a note where it was cut.
    confinement : str
        ``"bubblewrap"`` or ``"rlimits-only"``.
    notes : list of str
        Warnings for the results: weaker confinement, limits that killed the child, relaunches.
    uid : int or None
        The unprivileged uid the child ran as (when the grader is root), else ``None``.
    seconds : float
        Wall time of the run.
    backend : str
        How the child was started: ``"forkserver"``, ``"bubblewrap-root"``,
        ``"bubblewrap-userns"`` or ``"rlimits"`` (the last one used, when a fork server that
        died was replaced).
    """

    outcomes: dict[str, CallOutcome]
    cells: list[CellReport]
    stdout: str
    confinement: str
    notes: list[str] = field(default_factory=list)
    uid: int | None = None
    seconds: float = 0.0
    backend: str = ""
