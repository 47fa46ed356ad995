"""The cases every graded function is checked on, and the reference's answers to them.

Each assignment has a module here (``clipping``, ``euler``, ``arcball``, ``slerp``) with

- ``FUNCTIONS``: function name -> points, in the contract's order;
- ``PARAMETERS``: function name -> its parameters' names (to show a case's inputs by name);
- ``cases(seed=None) -> list[Case]``: hand-picked edge cases, seeded random cases and the
  contract's bad-input cases. The hand-picked ones never change; a per-student ``seed`` changes
  only the hidden random ones, reproducibly. ``seed=None`` means :data:`DEFAULT_SEED`.

Cases are plain data (numbers, lists, tuples, strings), so they can be sent to the sandbox and
written out for the student-side check. The answers come from :func:`expected`, which runs the
reference solutions in this process; this package is the grader's and never ships to students.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

from .. import ASSIGNMENTS

__all__ = ["DEFAULT_SEED", "Case", "case", "in_contract_order", "load", "expected",
           "reference_function", "seed_or_default"]

#: The seed of the hidden random cases when no per-student seed is given.
DEFAULT_SEED = 2003


@dataclass(frozen=True)
class Case:
    """One call of one graded function and how its answer is judged.

    Attributes
    ----------
    case_id : str
        ``"<function>/<label>"``, stable across runs and seeds.
    function : str
        The contract's function name.
    args : tuple
        Positional arguments, plain data.
    kwargs : dict
        Keyword arguments, plain data.
    visible : bool
        Whether students see this case in their notebook's check.
    comparison : str
        A key of :data:`autograder.compare.COMPARISONS`.
    tolerance : dict
        Options of the comparison: ``atol``, ``rtol`` and, where the kind needs them, ``order``
        (Euler), ``touch`` (a segment that only touches the window), ``axis_atol``.
    raises : str or None
        ``"ValueError"`` for a bad-input case, else ``None``.
    about : str
        What the case checks, in a few words.
    """

    case_id: str
    function: str
    args: tuple
    kwargs: dict = field(default_factory=dict)
    visible: bool = False
    comparison: str = "array"
    tolerance: dict = field(default_factory=lambda: {"atol": 1e-9, "rtol": 1e-7})
    raises: str | None = None
    about: str = ""

    def __hash__(self) -> int:
        return hash(self.case_id)


def case(function: str, label: str, *args, kwargs: dict | None = None, visible: bool = False,
         comparison: str = "array", tolerance: dict | None = None, raises: str | None = None,
         about: str = "") -> Case:
    """Build a :class:`Case`; arguments are converted to plain lists and floats."""
    options = {"atol": 1e-9, "rtol": 1e-7}
    options.update(tolerance or {})
    if raises is not None:
        comparison = "raises"
    return Case(
        case_id=f"{function}/{label}",
        function=function,
        args=tuple(_plain(a) for a in args),
        kwargs={k: _plain(v) for k, v in (kwargs or {}).items()},
        visible=visible,
        comparison=comparison,
        tolerance={k: _plain(v) for k, v in options.items()},
        raises=raises,
        about=about,
    )


def seed_or_default(seed: int | None) -> int:
    """The seed of the hidden random cases: ``seed``, or :data:`DEFAULT_SEED` for ``None``."""
    return DEFAULT_SEED if seed is None else int(seed)


def in_contract_order(every: list[Case], functions: dict[str, float]) -> list[Case]:
    """``every`` sorted by function in the order of ``functions`` (stable within a function)."""
    order = list(functions)
    return sorted(every, key=lambda c: order.index(c.function))


def _plain(value: Any) -> Any:
    """NumPy values as Python numbers and lists (tuples stay tuples), for JSON and the sandbox."""
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()
    if isinstance(value, tuple):
        return tuple(_plain(v) for v in value)
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def load(assignment: str) -> ModuleType:
    """The cases module of ``assignment``; ``KeyError`` naming it if there is no such assignment."""
    if assignment not in ASSIGNMENTS:
        raise KeyError(f"unknown assignment {assignment!r}; choose one of {', '.join(ASSIGNMENTS)}")
    return importlib.import_module(f"{__name__}.{assignment}")


def _assignment_of(function: str) -> str:
    for assignment in ASSIGNMENTS:
        if function in load(assignment).FUNCTIONS:
            return assignment
    raise KeyError(f"{function!r} is not a graded function")


def reference_function(function: str):
    """The reference solution's implementation of ``function``."""
    module = importlib.import_module(f"solutions.{_assignment_of(function)}")
    return getattr(module, function)


def expected(case: Case) -> Any:
    """The reference's answer to ``case`` (``None`` for a case that expects an exception).

    Raises
    ------
    AssertionError
        A bad-input case on which the reference does not raise the exception asked for, which
        would make the case wrong, not the submission.
    """
    function = reference_function(case.function)
    if case.raises is not None:
        try:
            function(*case.args, **case.kwargs)
        except Exception as exc:  # the reference must raise exactly what the case asks
            if type(exc).__name__ != case.raises:
                raise AssertionError(f"{case.case_id}: the reference raised {type(exc).__name__}")
            return None
        raise AssertionError(f"{case.case_id}: the reference did not raise {case.raises}")
    return function(*case.args, **case.kwargs)
