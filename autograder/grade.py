"""Grade one submission: program → sandbox → compare → diagnose → :class:`AssignmentResult`.

The student's code runs only in :mod:`autograder.sandbox`, once per submission, with every case
of the assignment as one call. The reference's answers and the misconception models' answers are
computed here, in the grader's process, once per ``(assignment, seed)`` and kept for the next
submission (a class is graded in one process). :func:`to_gradescope` turns a result into
Gradescope's ``results.json``.

Examples
--------
>>> result = grade_file("solutions/clipping.py", "clipping")   # doctest: +SKIP
>>> result.score == result.max_score
True
"""

from __future__ import annotations

import ast
import functools
import os
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from . import ASSIGNMENTS, cases as case_tables
from .cases import Case
from .concepts import CONCEPTS, Concept, score as concept_score
from .compare import Raised, compare
from .diagnose import diagnose
from .explain import explain
from .report import AssignmentResult, CaseResult, FunctionResult

__all__ = ["Prepared", "prepare", "grade_file", "grade_program", "judge", "to_gradescope",
           "missing_message"]

#: Sandbox outcome status -> the case status of :data:`autograder.report.STATUSES`.
_FAILURE_STATUS = {"timeout": "timeout", "crash": "crash", "missing": "missing",
                   "bad-value": "error"}


@dataclass
class Prepared:
    """Everything the grader knows about an assignment before it sees a submission.

    Attributes
    ----------
    assignment : str
    seed : int or None
    functions : dict of str to float
        Function -> points, in the contract's order.
    parameters : dict of str to tuple of str
    by_function : dict of str to list of Case
    reference : dict of str to Any
        Case id -> the value the comparison judges against (the exception's name for a
        bad-input case).
    models : dict of str to dict of str to list
        Function -> model key -> the model's answer on each of the function's cases.
    """

    assignment: str
    seed: int | None
    functions: dict[str, float]
    parameters: dict[str, tuple[str, ...]]
    by_function: dict[str, list[Case]]
    reference: dict[str, Any]
    models: dict[str, dict[str, list]]

    @property
    def cases(self) -> list[Case]:
        return [c for function in self.functions for c in self.by_function[function]]


def _model_answer(model, case: Case) -> Any:
    try:
        return model(*case.args, **case.kwargs)
    except Exception as exc:  # a model raising is an answer too ("it raises here")
        return Raised(type(exc).__name__, str(exc))


@functools.lru_cache(maxsize=64)
def prepare(assignment: str, seed: int | None = None) -> Prepared:
    """Cases, reference answers and model answers of ``assignment`` (cached per seed).

    Raises
    ------
    KeyError
        ``assignment`` is not one of :data:`autograder.ASSIGNMENTS`.
    """
    from .misconceptions import models_for

    table = case_tables.load(assignment)
    every = table.cases(seed)
    by_function = {function: [c for c in every if c.function == function]
                   for function in table.FUNCTIONS}
    reference = {c.case_id: (c.raises if c.raises else case_tables.expected(c)) for c in every}
    models = {
        function: {key: [_model_answer(model, c) for c in by_function[function]]
                   for key, model in models_for(assignment, function).items()}
        for function in table.FUNCTIONS
    }
    return Prepared(assignment, seed, dict(table.FUNCTIONS), dict(table.PARAMETERS), by_function,
                    reference, models)


def missing_message(function: str) -> str:
    return f"{function} is not defined (renamed?)"


def judge(case: Case, reference: Any, status: str, value: Any = None,
          exception: str | None = None, message: str = "") -> tuple[str, Any, str, float | None]:
    """The verdict on one call: ``(case status, answer for the diagnosis, message, error)``.

    Parameters
    ----------
    case : Case
    reference : Any
        What the comparison judges against (the exception's name for a bad-input case).
    status : str
        The call's outcome: ``"ok"``, ``"raised"``, ``"timeout"``, ``"crash"``, ``"missing"``
        or ``"bad-value"``.
    value, exception, message
        The decoded answer, the exception's builtin class name, the message.
    """
    if status == "ok":
        verdict = compare(case.comparison, reference, value, **case.tolerance)
        return ("pass" if verdict.ok else "fail"), value, verdict.message, verdict.error
    if status == "raised":
        raised = Raised(exception or "Exception", message)
        if case.raises is not None:
            verdict = compare("raises", reference, raised)
            return ("pass" if verdict.ok else "fail"), raised, verdict.message, None
        detail = f": {message}" if message else ""
        return "error", raised, f"raised {raised.name}{detail}", None
    if status == "missing":
        return "missing", Raised("missing"), missing_message(case.function), None
    words = {"timeout": "took too long (timed out)", "crash": "crashed the process",
             "bad-value": "returned a value that is not plain data"}
    text = words.get(status, status)
    if message:
        text = f"{text}: {message}"
    return _FAILURE_STATUS.get(status, "error"), Raised(status), text, None


def _inputs(case: Case, parameters: tuple[str, ...]) -> dict:
    inputs = dict(zip(parameters, case.args))
    inputs.update(case.kwargs)
    return inputs


def _function_result(prepared: Prepared, function: str, outcomes: dict) -> FunctionResult:
    points = prepared.functions[function]
    cases = prepared.by_function[function]
    results, answers = [], []
    for c in cases:
        outcome = outcomes[c.case_id]
        status, answer, message, error = judge(
            c, prepared.reference[c.case_id], outcome.status, outcome.value, outcome.exception,
            outcome.message)
        answers.append(answer)
        results.append(CaseResult(
            case_id=c.case_id, function=function, visible=c.visible,
            inputs=_inputs(c, prepared.parameters[function]),
            expected=None if c.raises else prepared.reference[c.case_id],
            returned=outcome.value if outcome.status == "ok" else None,
            status=status, message=message, error=error, raises=c.raises))
    passed = sum(r.passed for r in results)
    score = points * passed / len(results) if results else 0.0
    diagnosis = None
    if passed < len(results):
        diagnosis = diagnose([c.comparison for c in cases], [c.tolerance for c in cases],
                             answers, [prepared.reference[c.case_id] for c in cases],
                             prepared.models[function])
    return FunctionResult(function=function, points=points, score=score, cases=results,
                          diagnosis=diagnosis,
                          explanation=explain(diagnosis) if diagnosis else None)


def _concept_case_id(concept: Concept) -> str:
    return f"{concept.name}/answer"


def _concept_result(concept: Concept, outcome) -> FunctionResult:
    """The credit of one concept question, read from the submission's variable.

    The accepted answer is never shown: a wrong answer is told only that it is wrong.
    """
    if outcome.status == "ok":
        earned = concept_score(concept, outcome.value)
        status = "pass" if earned > 0 else "fail"
        message = "" if earned > 0 else "not the right answer; see the question again"
    elif outcome.status == "missing":
        earned, status, message = 0.0, "missing", f"{concept.name} is not set"
    else:
        earned, status = 0.0, _FAILURE_STATUS.get(outcome.status, "error")
        message = outcome.message or f"{concept.name} could not be read"
    case = CaseResult(case_id=_concept_case_id(concept), function=concept.name, visible=True,
                      inputs={}, expected=None,
                      returned=outcome.value if outcome.status == "ok" else None,
                      status=status, message=message)
    return FunctionResult(function=concept.name, points=float(concept.points),
                          score=float(earned), cases=[case])


def _defined_names(program) -> set[str]:
    """Names the program defines at top level (functions, classes, assignments), read by ``ast``."""
    names: set[str] = set()
    for cell in program.cells:
        try:
            tree = ast.parse(cell.source)
        except (SyntaxError, ValueError):
            continue
        for node in tree.body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(node.name)
            elif isinstance(node, ast.Assign):
                names.update(t.id for t in node.targets if isinstance(t, ast.Name))
            elif isinstance(node, (ast.Import, ast.ImportFrom)):
                names.update((a.asname or a.name).split(".")[0] for a in node.names)
    return names


def _other_assignment_note(program, assignment: str) -> str | None:
    defined = _defined_names(program)
    for other in ASSIGNMENTS:
        if other == assignment:
            continue
        theirs = [f for f in case_tables.load(other).FUNCTIONS if f in defined]
        if theirs:
            ours = ", ".join(case_tables.load(assignment).FUNCTIONS)
            return (f"This looks like the {other} assignment's notebook: it defines "
                    f"{', '.join(theirs)}, but none of the {assignment} assignment's functions "
                    f"({ours}). Did you submit the wrong file?")
    return None


def grade_program(program, assignment: str, *, seed: int | None = None, limits=None,
                  confinement: str = "auto") -> AssignmentResult:
    """Grade a loaded program (see :func:`autograder.notebook.load_program`).

    Parameters
    ----------
    program : autograder.notebook.Program
    assignment : str
        One of :data:`autograder.ASSIGNMENTS`.
    seed : int, optional
        Seed of the hidden random cases (a per-student seed); ``None`` for the default.
    limits : autograder.sandbox.Limits, optional
    confinement : {"auto", "bubblewrap", "rlimits"}

    Returns
    -------
    AssignmentResult
    """
    from .sandbox import Call, Limits, run_program

    prepared = prepare(assignment, seed)
    concepts = CONCEPTS.get(assignment, [])
    calls = [Call(c.case_id, c.function, c.args, c.kwargs) for c in prepared.cases]
    calls += [Call(_concept_case_id(q), q.name, variable=True) for q in concepts]
    # nbgrader's test cells hold the instructor's tests for stock nbgrader (in the source
    # notebook they import the grader itself); the kit grades the functions on its own.
    student_code = replace(program, cells=[c for c in program.cells if not c.autograder_tests])
    run = run_program(student_code, calls, limits or Limits(), confinement=confinement)
    functions = [_function_result(prepared, f, run.outcomes) for f in prepared.functions]
    concept_results = [_concept_result(q, run.outcomes[_concept_case_id(q)]) for q in concepts]
    notes = list(program.notes)
    notes += [f"{cell.label} failed: {cell.message}" for cell in run.cells if not cell.ok]
    if all(c.status == "missing" for f in functions for c in f.cases):
        other = _other_assignment_note(program, assignment)
        notes.append(other or f"None of the {assignment} assignment's functions "
                              f"({', '.join(prepared.functions)}) is defined.")
    notes += list(run.notes)
    return AssignmentResult(assignment=assignment, functions=functions + concept_results,
                            notes=notes,
                            confinement=run.confinement, seed=seed)


def unread_result(assignment: str, message: str, seed: int | None = None) -> AssignmentResult:
    """The result of a submission that could not be read: 0 on every function, and why."""
    table = case_tables.load(assignment)
    functions = [FunctionResult(function=f, points=p, score=0.0)
                 for f, p in table.FUNCTIONS.items()]
    functions += [FunctionResult(function=q.name, points=float(q.points), score=0.0)
                  for q in CONCEPTS.get(assignment, [])]
    return AssignmentResult(assignment=assignment, functions=functions,
                            notes=[f"The submission could not be read: {message}"],
                            confinement="not run", seed=seed)


def grade_file(path: str | os.PathLike, assignment: str, *, seed: int | None = None,
               limits=None, confinement: str = "auto") -> AssignmentResult:
    """Grade the ``.ipynb`` or ``.py`` file at ``path``; an unreadable file still gives a result.

    Raises
    ------
    KeyError
        ``assignment`` is not one of :data:`autograder.ASSIGNMENTS`.
    """
    from .notebook import SubmissionError, load_program

    case_tables.load(assignment)  # an unknown assignment is the caller's error, not the student's
    try:
        program = load_program(path)
    except SubmissionError as exc:
        return unread_result(assignment, str(exc), seed)
    return grade_program(program, assignment, seed=seed, limits=limits, confinement=confinement)


# --------------------------------------------------------------------------- results.json


def _show(value: Any) -> str:
    if isinstance(value, np.ndarray):
        text = np.array2string(value, precision=6, suppress_small=True, separator=", ",
                               max_line_width=10_000)
        return text.replace("\n", "")
    if isinstance(value, tuple):
        return "(" + ", ".join(_show(v) for v in value) + ")"
    if isinstance(value, list):
        if value and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return _show(np.asarray(value, dtype=float))
        return "[" + ", ".join(_show(v) for v in value) + "]"
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.9g}"
    text = repr(value)
    return text if len(text) <= 200 else text[:197] + "..."


def _case_text(case: CaseResult) -> str:
    inputs = ", ".join(f"{name}={_show(value)}" for name, value in case.inputs.items())
    lines = [f"✗ {case.case_id}: {case.message}", f"    inputs:   {inputs}"]
    if case.raises:
        lines.append(f"    expected: {case.raises} raised")
    else:
        lines.append(f"    expected: {_show(case.expected)}")
    if case.status in ("pass", "fail"):
        lines.append(f"    returned: {_show(case.returned)}")
    if case.error is not None:
        lines.append(f"    error:    {case.error:.3g}")
    return "\n".join(lines)


def _entry_output(function: FunctionResult, cases: list[CaseResult]) -> str:
    passed = sum(c.passed for c in cases)
    lines = [f"{passed} of {len(cases)} cases passed."]
    if function.explanation:
        lines.append(f"Diagnosis ({function.diagnosis}): {function.explanation}")
    lines += [_case_text(c) for c in cases if not c.passed]
    return "\n".join(lines)


def to_gradescope(result: AssignmentResult) -> dict:
    """``result`` as Gradescope's ``results.json``.

    Each function gets an entry for its visible cases (``"visible"``) and one for its hidden
    cases (``"after_published"``); their scores add up to the function's credit. Each entry's
    ``extra_data`` is ``{"function": NAME, "diagnosis": ID or None}``.
    """
    tests = []
    for function in result.functions:
        total = len(function.cases)
        extra = {"function": function.function, "diagnosis": function.diagnosis}
        if total == 0:
            tests.append({"name": function.function, "score": float(function.score),
                          "max_score": float(function.points),
                          "output": "Not graded: the submission could not be run.",
                          "visibility": "visible", "extra_data": dict(extra)})
            continue
        groups = [("visible cases", "visible", [c for c in function.cases if c.visible]),
                  ("hidden cases", "after_published", [c for c in function.cases if not c.visible])]
        groups = [g for g in groups if g[2]]
        earned_so_far = 0.0
        for index, (label, visibility, cases) in enumerate(groups):
            share = function.points * len(cases) / total
            if index == len(groups) - 1:
                earned = float(function.score) - earned_so_far
            else:
                earned = function.points * sum(c.passed for c in cases) / total
            earned_so_far += earned
            tests.append({"name": f"{function.function}: {label}",
                          "score": max(0.0, float(earned)), "max_score": float(share),
                          "output": _entry_output(function, cases), "visibility": visibility,
                          "extra_data": dict(extra)})
    notes = [f"Confinement: {result.confinement}."] + list(result.notes)
    return {
        "score": float(result.score),
        "max_score": float(result.max_score),
        "output": "\n".join(notes),
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
        "extra_data": {"assignment": result.assignment, "seed": result.seed,
                       "confinement": result.confinement},
    }
