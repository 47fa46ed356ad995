"""Does the grader score the concept questions from the submission's variables, as nbgrader does?"""

from pathlib import Path

import pytest

from autograder.concepts import CONCEPTS
from autograder.grade import grade_file, to_gradescope
from autograder.sandbox import Limits

REPO = Path(__file__).resolve().parents[1]
LIMITS = Limits(wall_seconds=20, cell_seconds=5, call_seconds=2)


def _euler_submission(tmp_path, answers: str) -> Path:
    source = (REPO / "examples/submissions/correct/euler/vectorised.py").read_text()
    path = tmp_path / "euler.py"
    path.write_text(source + "\n" + answers + "\n")
    return path


def _concept_scores(result) -> dict[str, float]:
    names = {q.name for q in CONCEPTS["euler"]}
    return {f.function: f.score for f in result.functions if f.function in names}


def test_right_concept_answers_earn_their_points(tmp_path):
    path = _euler_submission(tmp_path, 'GIMBAL_LOCK_AXES = {"z", "x"}\nGIMBAL_LOCK_FREEDOM = 2')
    result = grade_file(path, "euler", limits=LIMITS)
    assert _concept_scores(result) == {"GIMBAL_LOCK_AXES": 1.0, "GIMBAL_LOCK_FREEDOM": 1.0}
    assert result.score == result.max_score


def test_a_wrong_answer_earns_nothing_and_does_not_reveal_the_right_one(tmp_path):
    path = _euler_submission(tmp_path, 'GIMBAL_LOCK_AXES = ["x", "y"]\nGIMBAL_LOCK_FREEDOM = 2')
    result = grade_file(path, "euler", limits=LIMITS)
    assert _concept_scores(result)["GIMBAL_LOCK_AXES"] == 0.0
    entry = next(t for t in to_gradescope(result)["tests"] if t["name"].startswith("GIMBAL_LOCK_AXES"))
    assert entry["score"] == 0.0 and entry["max_score"] == 1.0
    assert entry["extra_data"] == {"function": "GIMBAL_LOCK_AXES", "diagnosis": None}
    assert "'z'" not in entry["output"]


@pytest.mark.parametrize("answers", ["", "GIMBAL_LOCK_AXES = None"], ids=["unset", "none"])
def test_an_unanswered_concept_scores_zero(tmp_path, answers):
    result = grade_file(_euler_submission(tmp_path, answers), "euler", limits=LIMITS)
    assert _concept_scores(result)["GIMBAL_LOCK_AXES"] == 0.0
