"""The concept questions: right answers in every accepted spelling earn the points, nothing else does."""

import math

import numpy as np
import pytest

from autograder.concepts import CONCEPTS, find, points_for, score
from autograder.notebook_sync import concept_answer_literal

ALL = [(assignment, concept) for assignment, concepts in CONCEPTS.items() for concept in concepts]
IDS = [f"{assignment}-{concept.name}" for assignment, concept in ALL]


@pytest.mark.parametrize(("assignment", "concept"), ALL, ids=IDS)
def test_the_notebooks_answer_earns_full_points(assignment, concept):
    answer = eval(concept_answer_literal(concept))  # the literal the solution cell holds
    assert points_for(assignment, concept.name, answer) == concept.points


@pytest.mark.parametrize(("assignment", "concept"), ALL, ids=IDS)
def test_a_missing_answer_earns_nothing(assignment, concept):
    assert points_for(assignment, concept.name, None) == 0.0


@pytest.mark.parametrize(
    "answer", [{"x", "z"}, {"Z", "X"}, ["z", "x"], ("x", "z"), "xz", "z, x", frozenset("xz")],
    ids=["set", "upper-case", "list", "tuple", "string", "string-with-comma", "frozenset"],
)
def test_gimbal_lock_axes_accept_any_spelling_of_x_and_z(answer):
    assert points_for("euler", "GIMBAL_LOCK_AXES", answer) == 1.0


@pytest.mark.parametrize(
    "answer", [{"x", "y"}, {"x"}, {"x", "y", "z"}, "xy", [1, 3], {"x", "w"}],
    ids=["x-y", "one-axis", "all-three", "string-x-y", "numbers", "unknown-axis"],
)
def test_gimbal_lock_axes_refuse_wrong_sets(answer):
    assert points_for("euler", "GIMBAL_LOCK_AXES", answer) == 0.0


@pytest.mark.parametrize("answer", ["B", "b", " B "], ids=["upper", "lower", "spaces"])
def test_slerp_to_minus_q_accepts_the_letter_b(answer):
    assert points_for("slerp", "SLERP_Q_TO_MINUS_Q", answer) == 1.0


@pytest.mark.parametrize("answer", ["A", "C", "D", "BC", 2], ids=["A", "C", "D", "two-letters", "number"])
def test_slerp_to_minus_q_refuses_other_answers(answer):
    assert points_for("slerp", "SLERP_Q_TO_MINUS_Q", answer) == 0.0


@pytest.mark.parametrize(
    "answer", [[1, 0, 0, 0], [-1, 0, 0, 0], np.array([-1.0, 0.0, 0.0, 1e-9])],
    ids=["plus-i", "minus-i", "array-within-tolerance"],
)
def test_y_roll_then_z_roll_is_an_x_roll_either_sign(answer):
    assert points_for("arcball", "Y_ROLL_THEN_Z_ROLL", answer) == 1.0


@pytest.mark.parametrize(
    "answer", [[0, 0, 0, 1], [0, 1, 0, 0], [1, 0, 0], "1000", [math.nan, 0, 0, 0]],
    ids=["identity", "y-roll", "three-numbers", "string", "nan"],
)
def test_y_roll_then_z_roll_refuses_other_quaternions(answer):
    assert points_for("arcball", "Y_ROLL_THEN_Z_ROLL", answer) == 0.0


@pytest.mark.parametrize("answer", [90, 180.1, math.inf, "180", True], ids=["slide-label", "off", "inf", "string", "bool"])
def test_x_roll_degrees_refuses_all_but_180(answer):
    assert points_for("arcball", "X_ROLL_PI_DEGREES", answer) == 0.0


def test_score_returns_a_python_float_that_nbgrader_can_read():
    value = score(find("arcball", "X_ROLL_PI_DEGREES"), np.float64(180.0))
    assert type(value) is float and repr(value) == "1.0"


def test_an_unknown_concept_is_a_key_error():
    with pytest.raises(KeyError, match="NO_SUCH"):
        points_for("euler", "NO_SUCH", 1)


def test_the_two_questions_the_course_asks_for_exist():
    assert find("euler", "GIMBAL_LOCK_AXES").kind == "axes"
    assert find("slerp", "SLERP_Q_TO_MINUS_Q").kind == "choice"
