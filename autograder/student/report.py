"""The grader's results as plain data: one case, one function, one submission.

These records are what the grader, the feedback pictures, the HTML page, the student-side check
and the class summary all read. They hold decoded values only (numbers, NumPy arrays, tuples,
``None``), never objects that came from a submission.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, fields
from typing import Any

#: Outcomes of one case, in the order a reader cares about them.
STATUSES = ("pass", "fail", "error", "timeout", "crash", "missing")


@dataclass
class CaseResult:
    """The verdict on one call of one student function.

    Attributes
    ----------
    case_id : str
        Stable id, ``"<function>/<label>"``, e.g. ``"clip_line/across"``.
    function : str
        The contract's function name.
    visible : bool
        Whether students see this case in their notebook's check.
    inputs : dict
        Argument name -> value, as passed to the function (for display and pictures).
    expected : Any
        The reference's answer (``None`` for a case that expects an exception, see ``raises``).
    returned : Any
        The submission's decoded answer, or ``None`` when it raised, hung or crashed.
    status : str
        One of :data:`STATUSES`.
    message : str
        What was wrong, in a sentence a student understands ("" on a pass).
    error : float or None
        Size of the error where it is a number (e.g. the largest absolute difference, an angle in
        radians), else ``None``.
    raises : str or None
        Name of the exception the contract asks for on this input (``"ValueError"``), else ``None``.
    about : str
        What the case checks, in a few words.
    """

    case_id: str
    function: str
    visible: bool
    inputs: dict
    expected: Any
    returned: Any
    status: str
    message: str = ""
    error: float | None = None
    raises: str | None = None
    about: str = ""

    @property
    def passed(self) -> bool:
        return self.status == "pass"


@dataclass
class FunctionResult:
    """All cases of one graded function and the credit they earn.

    Attributes
    ----------
    function : str
    points : float
        The function's share of the assignment's score.
    score : float
        Points earned: ``points`` times the fraction of cases passed.
    cases : list of CaseResult
    diagnosis : str or None
        A misconception id from the contract, or ``None`` (always ``None`` on full credit): the
        primary one where two defects show.
    explanation : str or None
        The diagnosis (or both) as sentences with a pointer to the lecture section.
    picture : str or None
        The kind of comparison picture its cases get (:mod:`autograder.student.plots`), chosen by
        the answer's representation; ``None`` for a question with nothing to draw.
    diagnoses : tuple of str
        Every misconception id the answers show, the primary first: ``(diagnosis,)``, or two ids
        where two defects show at once, or ``()``.
    libraries : tuple of str
        The libraries (:data:`autograder.sandbox.records.LIBRARIES`) whose functions ran while
        this function was graded, sorted; ``()`` when none did (:mod:`autograder.libraries`).
    """

    function: str
    points: float
    score: float
    cases: list[CaseResult] = field(default_factory=list)
    diagnosis: str | None = None
    explanation: str | None = None
    picture: str | None = None
    diagnoses: tuple = ()
    libraries: tuple = ()

    @property
    def full_credit(self) -> bool:
        return self.score == self.points


@dataclass
class AssignmentResult:
    """One submission graded against one assignment.

    Attributes
    ----------
    assignment : str
        One of :data:`autograder.ASSIGNMENTS`.
    functions : list of FunctionResult
    notes : list of str
        What the student and the instructor must know beyond the cases: a cell that failed, a
        magic that was refused, a submission that could not be read, a weaker sandbox.
    confinement : str
        ``"bubblewrap"`` or the name of the weaker fallback that ran the code.
    seed : int or None
        The seed of the hidden random cases.
    """

    assignment: str
    functions: list[FunctionResult] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    confinement: str = "bubblewrap"
    seed: int | None = None

    @property
    def score(self) -> float:
        return sum(f.score for f in self.functions)

    @property
    def max_score(self) -> float:
        return sum(f.points for f in self.functions)


# --------------------------------------------------------------------------- as JSON text

#: The most scalars one stored result may hold (its cases' inputs, expected and returned values).
MAX_RESULT_ELEMENTS = 2_000_000


#: The layout of :func:`result_to_json`'s text; results of the first layout (every record a
#: tagged dict of pairs) are still read.
RESULT_FORMAT = 2


def result_to_json(result: AssignmentResult) -> str:
    """``result`` as one line of JSON, its values in the kit's wire format (never pickle).

    Results cross process and machine boundaries (a pool worker, a Dask worker) and are kept in
    the resume journal. The records are JSON objects of their fields; every field value that is
    not a string, a boolean, ``None`` or a finite float travels tagged (:mod:`.wire`): arrays
    keep dtype and shape, tuples stay tuples, NaN survives, and a dict a submission returned
    stays a dict of pairs, so no returned value can pass itself off as a record or a tag.
    """
    from . import wire

    budget = wire.Budget(MAX_RESULT_ELEMENTS)

    def record(item, nested: str = "") -> dict:
        return {f.name: _field(getattr(item, f.name), wire.encode, budget)
                for f in fields(item) if f.name != nested}

    functions = []
    for function in result.functions:
        plain = record(function, "cases")
        plain["cases"] = [record(case) for case in function.cases]
        functions.append(plain)
    plain = record(result, "functions")
    plain["functions"] = functions
    plain["format"] = RESULT_FORMAT
    return json.dumps(plain, allow_nan=False, separators=(",", ":"))


def _field(value, convert, budget):
    """A field's value as it is written (``convert`` is :func:`.wire.encode`) or read back
    (:func:`.wire.decode`): as it is when JSON holds it exactly, through the wire otherwise."""
    cls = type(value)
    if value is None or cls is str or cls is bool or (cls is float and math.isfinite(value)):
        return value
    return convert(value, budget=budget)


def without_passed_values(result: AssignmentResult) -> AssignmentResult:
    """A copy of ``result`` that keeps the values of its failed cases only.

    What the feedback page, the class reports and the journal show of a passed case is its id,
    its visibility and its verdict; its inputs, expected and returned values (most of a
    result's size, as most cases pass) become ``{}``, ``None`` and ``None``. Grading a class
    stores and sends results this way: half the bytes to encode, send and decode per hand-in.
    """
    from dataclasses import replace

    functions = []
    for function in result.functions:
        cases = [replace(case, inputs={}, expected=None, returned=None) if case.passed else case
                 for case in function.cases]
        functions.append(replace(function, cases=cases))
    return replace(result, functions=functions, notes=list(result.notes))


def result_from_json(text: str) -> AssignmentResult:
    """The :class:`AssignmentResult` that :func:`result_to_json` wrote (in either layout)."""
    from . import wire

    data = json.loads(text)
    if isinstance(data, dict) and data.get("format") == RESULT_FORMAT:
        budget = wire.Budget(MAX_RESULT_ELEMENTS)

        def record(item, nested: str = "") -> dict:
            if not isinstance(item, dict):
                raise wire.WireError("a malformed result: a record was expected")
            return {name: value if name == nested else _field(value, wire.decode, budget)
                    for name, value in item.items()}

        data = record(data, "functions")
        functions = []
        for function in _list(data.get("functions")):
            function = record(function, "cases")
            function["cases"] = [record(case) for case in _list(function.get("cases"))]
            functions.append(function)
        data["functions"] = functions
    else:
        data = wire.decode(data, max_elements=MAX_RESULT_ELEMENTS)
    if not isinstance(data, dict):
        raise wire.WireError("a result that is not a record")
    case_names = {f.name for f in fields(CaseResult)}
    function_names = {f.name for f in fields(FunctionResult)} - {"cases"}
    functions = []
    for function in _list(data["functions"]):
        cases = [CaseResult(**{k: v for k, v in case.items() if k in case_names})
                 for case in function["cases"]]
        values = {k: v for k, v in function.items() if k in function_names}
        functions.append(FunctionResult(**values, cases=cases))
    return AssignmentResult(assignment=data["assignment"], functions=functions,
                            notes=list(data.get("notes", [])),
                            confinement=data.get("confinement", "bubblewrap"),
                            seed=data.get("seed"))


def _list(value) -> list:
    from .wire import WireError

    if not isinstance(value, list):
        raise WireError("a malformed result: a list was expected")
    return value

