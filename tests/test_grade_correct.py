"""Do correct implementations written in different styles get full credit and no diagnosis?

Each submission is graded once, through the sandbox, and each function checked in its own test.
"""

import functools
import tempfile
from pathlib import Path

import pytest

from autograder import ASSIGNMENTS, specs
from autograder.grade import grade_file
from examples import corpus

SUBMISSIONS = {(s.assignment, s.name): s for a in ASSIGNMENTS for s in corpus.correct(a)}
PAIRS = [(a, name, f) for (a, name) in SUBMISSIONS for f in specs.load(a).points]
WORK = Path(tempfile.mkdtemp(prefix="grade-correct-"))


@functools.lru_cache(maxsize=None)
def graded(assignment: str, name: str):
    path = WORK / f"{assignment}-{name}.py"
    path.write_text(SUBMISSIONS[assignment, name].source, encoding="utf-8")
    result = grade_file(path, assignment)
    return {f.function: f for f in result.functions}


def test_there_are_three_styles_per_assignment():
    assert all(len(corpus.correct(a)) >= 3 for a in ASSIGNMENTS)


@pytest.mark.parametrize("assignment, name, function", PAIRS,
                         ids=[f"{a}-{n}-{f}" for a, n, f in PAIRS])
def test_correct_implementation_gets_full_credit(assignment, name, function):
    result = graded(assignment, name)[function]
    failed = [(c.case_id, c.message) for c in result.cases if not c.passed]
    assert result.full_credit, failed
    assert result.score == result.points == specs.load(assignment).points[function]
    assert result.picture == specs.load(assignment).function(function).picture


@pytest.mark.parametrize("assignment, name, function", PAIRS,
                         ids=[f"{a}-{n}-{f}" for a, n, f in PAIRS])
def test_correct_implementation_gets_no_diagnosis(assignment, name, function):
    assert graded(assignment, name)[function].diagnosis is None


def test_the_calls_of_an_assignment_are_made_once_per_seed():
    """Each case's call is made (and encoded) once for a class, not once per hand-in."""
    from autograder.grade import prepare

    prepared = prepare("clipping", 7)
    assert prepared.calls is prepare("clipping", 7).calls
    assert [call.case_id for call in prepared.calls] == [case.case_id for case in prepared.cases]
    assert prepare("clipping", 8).calls is not prepared.calls
