"""The short concept questions of the assignments, defined once for every grader.

Some questions are about an idea, not a function: which axes line up at gimbal lock, what slerp
does from q to −q. Each is a module-level variable the student sets in the notebook
(``GIMBAL_LOCK_AXES = {"x", "z"}``). Stock nbgrader scores it through :func:`points_for` in the
notebook's hidden test cell; the kit's grader reads the same variable from the submission as plain
data and scores it with :func:`score`, so both give the same credit.

This module holds the accepted answers, so it is part of the grader, never of the student bundle.

Examples
--------
>>> points_for("euler", "GIMBAL_LOCK_AXES", ["Z", "x"])
1.0
>>> points_for("slerp", "SLERP_Q_TO_MINUS_Q", "a")
0.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["CONCEPTS", "Concept", "answer_source", "find", "points_for", "score"]

#: Ways a concept's answer is read. ``choice``: one letter of a multiple-choice question, case and
#: surrounding spaces ignored. ``axes``: a set of axis names (a set, list, tuple or string such as
#: ``"xz"``), order and case ignored. ``number``: a real number, within ``tolerance``.
#: ``quaternion``: four numbers ``[x, y, z, w]``, q and −q both right, within ``tolerance``.
KINDS = ("choice", "axes", "number", "quaternion")


@dataclass(frozen=True)
class Concept:
    """One short autograded answer.

    Attributes
    ----------
    name : str
        The notebook variable that holds the answer, e.g. ``"GIMBAL_LOCK_AXES"``.
    question : str
        The question as the notebook asks it (with its options, for a multiple choice).
    points : float
        Credit for a right answer; a wrong or missing one earns 0.
    accepted : tuple
        The right answers in the form of ``kind``: letters for ``choice``, one frozenset of axis
        names for ``axes``, one number for ``number``, one ``[x, y, z, w]`` for ``quaternion``.
    kind : str
        One of :data:`KINDS`.
    tolerance : float
        Absolute tolerance for ``number`` and ``quaternion``.
    """

    name: str
    question: str
    points: float
    accepted: tuple
    kind: str = "choice"
    tolerance: float = 1e-6


def _axes(value: Any) -> frozenset[str] | None:
    """Axis names in ``value`` as a frozenset of ``"x"``, ``"y"``, ``"z"``; ``None`` if unreadable."""
    if isinstance(value, str):
        names = [char for char in value.lower() if not char.isspace() and char not in ",;"]
    elif isinstance(value, (set, frozenset, list, tuple)):
        if not all(isinstance(item, str) for item in value):
            return None
        names = [item.strip().lower() for item in value]
    else:
        return None
    if not names or any(name not in ("x", "y", "z") for name in names):
        return None
    return frozenset(names)


def _numbers(value: Any, size: int | None) -> np.ndarray | None:
    """``value`` as finite floats (a scalar when ``size`` is None); ``None`` if it is not that."""
    if isinstance(value, (str, bytes, bool)):
        return None
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        return None
    expected = () if size is None else (size,)
    if array.shape != expected or not np.all(np.isfinite(array)):
        return None
    return array


def score(concept: Concept, value: Any) -> float:
    """Credit for ``value`` as the answer to ``concept``: ``concept.points`` or 0.0.

    Parameters
    ----------
    concept : Concept
    value : object
        What the student's variable holds (plain data: str, number, list, tuple, set, array).

    Returns
    -------
    float
        A Python float, so that a notebook cell ending in this call shows a number nbgrader reads.
    """
    right = False
    if concept.kind == "choice":
        right = isinstance(value, str) and value.strip().upper() in concept.accepted
    elif concept.kind == "axes":
        right = _axes(value) in concept.accepted
    elif concept.kind == "number":
        number = _numbers(value, None)
        right = number is not None and any(
            math.isclose(float(number), want, rel_tol=0.0, abs_tol=concept.tolerance)
            for want in concept.accepted
        )
    elif concept.kind == "quaternion":
        quat = _numbers(value, 4)
        right = quat is not None and any(
            min(np.max(np.abs(quat - want)), np.max(np.abs(quat + want))) <= concept.tolerance
            for want in (np.asarray(answer, dtype=float) for answer in concept.accepted)
        )
    else:
        raise ValueError(f"concept.kind must be one of {', '.join(KINDS)}, got {concept.kind!r}")
    return float(concept.points) if right else 0.0


CONCEPTS: dict[str, list[Concept]] = {
    "clipping": [
        Concept(
            name="TRIVIAL_REJECT_TEST",
            question=(
                "Which test on the outcodes c0, c1 of a segment's ends rejects it at once?\n"
                "  A: c0 | c1 == 0    B: c0 & c1 != 0    C: c0 ^ c1 != 0    D: c0 == c1"
            ),
            points=1.0,
            accepted=("B",),
        ),
    ],
    "euler": [
        Concept(
            name="GIMBAL_LOCK_AXES",
            question=(
                "With order \"xyz\" (R = Rz(c) Ry(b) Rx(a)) and b = π/2, which two world axes do "
                "the first and the third rotation turn about in effect? Give a set of two axis "
                "names, e.g. {\"x\", \"y\"}."
            ),
            points=1.0,
            accepted=(frozenset({"x", "z"}),),
            kind="axes",
        ),
        Concept(
            name="GIMBAL_LOCK_FREEDOM",
            question="How many degrees of freedom do the three angles still control at gimbal lock?",
            points=1.0,
            accepted=(2.0,),
            kind="number",
        ),
    ],
    "arcball": [
        Concept(
            name="X_ROLL_PI_DEGREES",
            question="The slides' \"x-roll of π radians\": how many degrees does it turn?",
            points=1.0,
            accepted=(180.0,),
            kind="number",
        ),
        Concept(
            name="Y_ROLL_THEN_Z_ROLL",
            question=(
                "The unit quaternion [x, y, z, w] of a y-roll of π followed by a z-roll of π "
                "(either sign)."
            ),
            points=1.0,
            accepted=((1.0, 0.0, 0.0, 0.0),),
            kind="quaternion",
        ),
        Concept(
            name="ARCBALL_TURN_FACTOR",
            question=(
                "A drag from p0 to p1 on the arcball spans the arc angle α on the ball. "
                "By what multiple of α does the model turn?"
            ),
            points=1.0,
            accepted=(2.0,),
            kind="number",
        ),
    ],
    "slerp": [
        Concept(
            name="SLERP_Q_TO_MINUS_Q",
            question=(
                "What does slerp (the shorter way, as the contract asks) do from q to −q?\n"
                "  A: a full turn (360°) about the axis of q\n"
                "  B: nothing: q and −q are the same orientation, so it stays at q\n"
                "  C: a half turn (180°)\n"
                "  D: it cannot be defined and must raise an error"
            ),
            points=1.0,
            accepted=("B",),
        ),
        Concept(
            name="LERP_FASTEST_AT",
            question=(
                "Normalised lerp between two orientations 120° apart: at which t in [0, 1] does "
                "the orientation turn fastest?"
            ),
            points=1.0,
            accepted=(0.5,),
            kind="number",
            tolerance=1e-9,
        ),
    ],
}


def find(assignment: str, name: str) -> Concept:
    """The concept called ``name`` in ``assignment``; ``KeyError`` when there is none."""
    for concept in CONCEPTS[assignment]:
        if concept.name == name:
            return concept
    raise KeyError(f"{assignment} has no concept question {name!r}")


def points_for(assignment: str, name: str, value: Any) -> float:
    """Credit for ``value`` as the answer to the concept ``name`` of ``assignment``.

    This is what a notebook's hidden test cell calls; its result, the cell's last expression, is
    the partial credit nbgrader records.
    """
    return score(find(assignment, name), value)


def _literal(concept: Concept) -> str:
    """The first accepted answer of ``concept`` as Python source."""
    answer = concept.accepted[0]
    if concept.kind == "axes":
        return "{" + ", ".join(repr(name) for name in sorted(answer)) + "}"
    if concept.kind == "quaternion":
        return repr([float(x) for x in answer])
    return repr(answer)


def answer_source(assignment: str) -> str:
    """Python lines that set every concept variable of ``assignment`` to an accepted answer.

    The reference answer to the concept questions, as a module would give it (the instructor's
    solution notebook sets the same variables in its solution cells).

    Examples
    --------
    >>> print(answer_source("euler"))
    GIMBAL_LOCK_AXES = {'x', 'z'}
    GIMBAL_LOCK_FREEDOM = 2.0
    """
    return "\n".join(f"{q.name} = {_literal(q)}" for q in CONCEPTS.get(assignment, []))
