"""Grade one submission: program → sandbox → the one judge → :class:`AssignmentResult`.

The student's code runs only in :mod:`autograder.sandbox`, once per submission, with every case
of the assignment (concept answers included) as one call. The reference's answers and the
misconception models' answers are computed here, in the grader's process, once per
``(assignment, seed)`` and kept for the next submission (a class is graded in one process).
Verdicts, scores and diagnoses come from :mod:`autograder.student.judge`, the same judge the
student's ``check()`` and nbgrader's in-kernel scorer use. :mod:`autograder.results_json` turns a
result into Gradescope's ``results.json``.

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

from . import ASSIGNMENTS, specs
from .results_json import to_gradescope
from .text import clean_result
from .student.case import Case
from .student.compare import Raised
from .student.judge import Question, judge_function
from .student.report import AssignmentResult, FunctionResult

__all__ = ["Prepared", "prepare", "grade_file", "grade_program", "to_gradescope",
           "unread_result"]


@dataclass
class Prepared:
    """Everything the grader knows about an assignment before it sees a submission.

    Attributes
    ----------
    assignment : str
    seed : int or None
    questions : dict of str to Question
        Function or concept name -> its facts for the judge, functions first, in notebook order.
    by_question : dict of str to list of Case
    expected : dict of str to Any
        Case id -> the reference's answer (the accepted answer of a concept).
    models : dict of str to dict of str to list
        Function -> model key -> the model's answer on each of the function's cases.
    """

    assignment: str
    seed: int | None
    questions: dict[str, Question]
    by_question: dict[str, list[Case]]
    expected: dict[str, Any]
    models: dict[str, dict[str, list]]

    @property
    def cases(self) -> list[Case]:
        return [c for name in self.questions for c in self.by_question[name]]

    @functools.cached_property
    def calls(self) -> tuple:
        """The sandbox's call of each case, in :attr:`cases` order: made once and kept with the
        cached preparation, so that each call is encoded once for the whole class."""
        from .sandbox import Call

        return tuple(Call(c.case_id, c.function, c.args, c.kwargs, variable=c.variable)
                     for c in self.cases)

    def judge(self, name: str, outcomes: dict) -> FunctionResult:
        """The one judge's verdict on question ``name``, from the outcomes by case id."""
        cases = self.by_question[name]
        return judge_function(self.questions[name], cases,
                              [self.expected[c.case_id] for c in cases],
                              [outcomes[c.case_id] for c in cases], self.models.get(name))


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
    spec = specs.load(assignment)
    every = spec.cases(seed)
    questions: dict[str, Question] = {}
    by_question: dict[str, list[Case]] = {}
    models: dict[str, dict[str, list]] = {}
    for function in spec.functions:
        cases = [c for c in every if c.function == function.name]
        questions[function.name] = Question(function.name, function.points,
                                            spec.parameters(function.name), function.picture)
        by_question[function.name] = cases
        models[function.name] = {key: [_model_answer(model, c) for c in cases]
                                 for key, model in function.models.items()}
    for concept in spec.concepts:
        questions[concept.name] = Question(concept.name, concept.points)
        by_question[concept.name] = [concept.case()]
    expected = {c.case_id: spec.expected(c) for cases in by_question.values() for c in cases}
    return Prepared(assignment, seed, questions, by_question, expected, models)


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
    ours = ", ".join(specs.load(assignment).points)
    for other in ASSIGNMENTS:
        if other == assignment:
            continue
        theirs = [f for f in specs.load(other).points if f in defined]
        if theirs:
            return (f"This looks like the {other} assignment's notebook: it defines "
                    f"{', '.join(theirs)}, but none of the {assignment} assignment's functions "
                    f"({ours}). Did you submit the wrong file?")
    return None


def grade_program(program, assignment: str, *, seed: int | None = None, limits=None,
                  confinement: str = "auto", libraries: str = "report",
                  only: str | None = None) -> AssignmentResult:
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
    libraries : {"report", "forbid"}
        The assignment's library policy (:mod:`autograder.libraries`).
    only : str, optional
        Grade this one question (a regrade of one function): the result holds only it.

    Returns
    -------
    AssignmentResult
    """
    from .libraries import apply_policy, check_policy, libraries_by_function
    from .sandbox import Limits, run_program

    check_policy(libraries)
    prepared = prepare(assignment, seed)
    if only is not None and only not in prepared.questions:
        raise KeyError(f"{assignment} has no function {only!r}")
    calls = [call for call in prepared.calls if only is None or call.function == only]
    # nbgrader's test cells hold the instructor's tests for stock nbgrader (in the source
    # notebook they import the grader itself); the kit grades the functions on its own.
    student_code = replace(program, cells=[c for c in program.cells if not c.autograder_tests])
    run = run_program(student_code, calls, limits or Limits(), confinement=confinement)
    results = [_judged(prepared, name, run.outcomes) for name in prepared.questions
               if only is None or name == only]
    notes = list(program.notes)
    failed = [cell for cell in run.cells if not cell.ok]
    # A cell that stops at a question not answered yet (the stub's NotImplementedError, a
    # stretch question left for later) says nothing the questions' own scores do not say, so it
    # is not put before the student as something to read.
    unanswered = [cell for cell in failed if cell.message.startswith("NotImplementedError")]
    notes += [f"{cell.label} failed: {cell.message}" for cell in failed if cell not in unanswered]
    functions = [r for r in results if r.function in specs.load(assignment).points]
    if functions and all(c.status == "missing" for f in functions for c in f.cases):
        other = _other_assignment_note(program, assignment)
        notes.append(other or f"None of the {assignment} assignment's functions "
                              f"({', '.join(f.function for f in functions)}) is defined.")
    notes += list(run.notes)
    # Messages, notes and returned strings came from the submission: encodable, printable and
    # bounded from here on, whatever reads the result.
    result = AssignmentResult(assignment=assignment, functions=results, notes=notes,
                              confinement=run.confinement, seed=seed)
    # The policy is the parent's: the child only says what ran.
    result = apply_policy(result, libraries_by_function(prepared.by_question, run.outcomes),
                          libraries)
    return clean_result(result)


def _judged(prepared: Prepared, name: str, outcomes: dict) -> FunctionResult:
    """The judge's verdict on one question; if judging itself fails on some answer (a bug of
    the kit's that an answer found), that question scores 0 with the reason, and only it."""
    try:
        return prepared.judge(name, outcomes)
    except Exception as exc:  # noqa: BLE001 - one question's answers must not stop the rest
        question = prepared.questions[name]
        return FunctionResult(function=name, points=question.points, score=0.0,
                              picture=question.picture,
                              explanation=f"the grader could not judge these answers "
                                          f"({type(exc).__name__}); ask your instructor")


def unread_result(assignment: str, message: str, seed: int | None = None) -> AssignmentResult:
    """The result of a submission that could not be read: 0 on every question, and why."""
    questions = prepare(assignment, seed).questions.values()
    return clean_result(AssignmentResult(
        assignment=assignment,
        functions=[FunctionResult(function=q.name, points=q.points, score=0.0, picture=q.picture)
                   for q in questions],
        notes=[f"The submission could not be read: {message}"], confinement="not run", seed=seed))


def grade_file(path: str | os.PathLike, assignment: str, *, seed: int | None = None,
               limits=None, confinement: str = "auto", libraries: str = "report",
               only: str | None = None) -> AssignmentResult:
    """Grade the ``.ipynb`` or ``.py`` file at ``path``; an unreadable file still gives a result.

    Raises
    ------
    KeyError
        ``assignment`` is not one of :data:`autograder.ASSIGNMENTS`.
    """
    from .notebook import SubmissionError, load_program

    specs.load(assignment)  # an unknown assignment is the caller's error, not the student's
    try:
        program = load_program(path)
    except SubmissionError as exc:
        return unread_result(assignment, str(exc), seed)
    return grade_program(program, assignment, seed=seed, limits=limits, confinement=confinement,
                         libraries=libraries, only=only)
