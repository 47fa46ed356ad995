"""The grader's credit for one function, computed in the calling process (for nbgrader's tests).

Stock ``nbgrader autograde`` runs a notebook's hidden test cells in the student's own kernel.
A test cell that ends in ``points("slerp", "slerp", slerp)`` gives there the same credit that
``python -m autograder grade`` gives honest code, over the same cases and seed, so the two
graders agree on partly right notebooks.

This is **not confined**: the function runs in this process, and a submission that patches NumPy
or lies about its answers can fool it, as it can fool any test run in the student's kernel. The
kit's own grader (:mod:`autograder.grade`) runs student code only in the sandbox.
"""

from __future__ import annotations

import builtins
import contextlib
import copy
import io
import warnings
from typing import Callable

from .grade import judge, prepare

__all__ = ["points"]


def _builtin_name(exc: BaseException) -> str:
    """The nearest builtin exception class, as the sandbox reports it."""
    for cls in type(exc).__mro__:
        if getattr(builtins, cls.__name__, None) is cls:
            return cls.__name__
    return "Exception"


def points(assignment: str, function_name: str, func: Callable, seed: int | None = None) -> float:
    """Points ``func`` earns as ``function_name`` of ``assignment``: points × fraction passed.

    Parameters
    ----------
    assignment : str
        One of :data:`autograder.ASSIGNMENTS`.
    function_name : str
        The contract's name of the function.
    func : callable
        The student's implementation.
    seed : int, optional
        Seed of the hidden random cases; ``None`` for the default (as ``grade`` uses).

    Returns
    -------
    float
        A Python float, so that a test cell ending in this call shows a number nbgrader reads.
    """
    prepared = prepare(assignment, seed)
    if function_name not in prepared.functions:
        raise KeyError(f"{function_name!r} is not a graded function of {assignment!r}")
    cases = prepared.by_function[function_name]
    # nbgrader scores a test cell that wrote to stderr as 0, so a RuntimeWarning raised by the
    # student's code on one case would cost the whole function; the kit's grader ignores it too.
    with warnings.catch_warnings(), contextlib.redirect_stderr(io.StringIO()):
        warnings.simplefilter("ignore")
        passed = sum(_passes(func, case, prepared.reference[case.case_id]) for case in cases)
    return float(prepared.functions[function_name] * passed / len(cases))


def _passes(func: Callable, case, reference) -> bool:
    """Whether ``func`` answers ``case`` right (an exception is right only for bad input)."""
    args, kwargs = copy.deepcopy(case.args), copy.deepcopy(case.kwargs)
    try:
        value = func(*args, **kwargs)
    except Exception as exc:
        status, _, _, _ = judge(case, reference, "raised", exception=_builtin_name(exc),
                                message=str(exc))
    else:
        status, _, _, _ = judge(case, reference, "ok", value)
    return status == "pass"
