"""Does the in-process scoring for nbgrader's test cells give the grader's credit?"""

import functools
import tempfile
from pathlib import Path

import pytest

from autograder.grade import grade_file
from autograder.inprocess import points
from examples import corpus

CHOSEN = ["slerp_is_nlerp", "slerp_no_guard", "quat_to_axis_angle_acos", "clip_line_first_end_only",
          "matrix_to_euler_asin", "arcball_point_y_down"]
SUBMISSIONS = [s for s in corpus.buggy() if s.name in CHOSEN]
WORK = Path(tempfile.mkdtemp(prefix="inprocess-"))


def _namespace(source: str) -> dict:
    namespace: dict = {"__name__": "submission"}
    exec(compile(source, "submission", "exec"), namespace)  # trusted corpus code, in-process
    return namespace


@functools.lru_cache(maxsize=None)
def _graded(assignment: str, name: str):
    submission = next(s for s in SUBMISSIONS if s.name == name)
    path = WORK / f"{name}.py"
    path.write_text(submission.source, encoding="utf-8")
    return {f.function: f.score for f in grade_file(path, assignment).functions}


PAIRS = [(s, f) for s in SUBMISSIONS for f in s.expect]


@pytest.mark.parametrize("submission, function", PAIRS, ids=[f"{s.name}-{f}" for s, f in PAIRS])
def test_points_match_the_graders_credit_on_a_bug(submission, function):
    func = _namespace(submission.source)[function]
    assert points(submission.assignment, function, func) == pytest.approx(
        _graded(submission.assignment, submission.name)[function])


@pytest.mark.parametrize("assignment, function, points_wanted", [
    ("slerp", "slerp", 4.0), ("clipping", "clip_polygon", 3.0), ("euler", "matrix_to_euler", 3.0),
])
def test_points_give_full_credit_to_the_reference(assignment, function, points_wanted):
    func = _namespace(corpus.reference_source(assignment))[function]
    assert points(assignment, function, func) == points_wanted


def test_points_of_a_stub_are_zero():
    def slerp(q0, q1, t):
        raise NotImplementedError()

    assert points("slerp", "slerp", slerp) == 0.0


def test_points_refuse_an_unknown_function():
    with pytest.raises(KeyError):
        points("slerp", "squad", lambda *a: None)
