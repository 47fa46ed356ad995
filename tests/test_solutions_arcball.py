"""The arcball reference: quaternions against SciPy's Rotation (scalar-last like the kit), half
turns, tiny angles, antiparallel vectors and the ball's rim."""

import doctest
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import solutions.arcball
from solutions.arcball import (
    arcball_point,
    arcball_quat,
    arcball_update,
    matrix_to_quat,
    quat_conjugate,
    quat_from_axis_angle,
    quat_multiply,
    quat_rotate,
    quat_to_axis_angle,
    quat_to_matrix,
    rotate_axis_angle,
    rotation_between,
)
from tests.oracles import (
    assert_close,
    assert_same_rotation,
    check_arcball_point,
    check_arcball_quat_turns_twice_the_arc,
    check_matrix_to_quat,
    check_quat_to_axis_angle,
    check_raises_value_error,
    check_rotation_between,
)


def random_quaternion(seed):
    q = np.random.default_rng(seed).normal(size=4)
    return q / np.linalg.norm(q)


SEEDS = range(6)
seed_ids = lambda seed: f"seed-{seed}"  # noqa: E731


def test_quat_multiply_follows_hamilton_i_j_is_k():
    assert_close(quat_multiply([1, 0, 0, 0], [0, 1, 0, 0]), [0, 0, 1, 0], 0)


@pytest.mark.parametrize("seed", SEEDS, ids=seed_ids)
def test_quat_multiply_composes_like_scipy(seed):
    q1, q2 = random_quaternion(seed), random_quaternion(seed + 100)
    expected = (Rotation.from_quat(q1) * Rotation.from_quat(q2)).as_quat()
    assert_same_rotation(quat_multiply(q1, q2), expected)


def test_quat_conjugate_negates_the_vector_part():
    assert_close(quat_conjugate([1, -2, 3, 4]), [-1, 2, -3, 4], 0)


@pytest.mark.parametrize("seed", SEEDS, ids=seed_ids)
def test_quat_from_axis_angle_matches_scipy(seed):
    rng = np.random.default_rng(seed)
    axis, angle = rng.normal(size=3), rng.uniform(-2 * math.pi, 2 * math.pi)
    expected = Rotation.from_rotvec(angle * axis / np.linalg.norm(axis)).as_quat()
    assert_same_rotation(quat_from_axis_angle(axis, angle), expected)


def test_quat_from_axis_angle_uses_the_half_angle():
    assert_close(quat_from_axis_angle([0, 0, 1], math.pi), [0, 0, 1, 0], 1e-16)


@pytest.mark.parametrize("seed", SEEDS, ids=seed_ids)
def test_quat_to_matrix_matches_scipy(seed):
    q = random_quaternion(seed)
    assert_close(quat_to_matrix(q), Rotation.from_quat(q).as_matrix(), 1e-15, "matrix")


@pytest.mark.parametrize("seed", SEEDS, ids=seed_ids)
def test_quat_to_matrix_acts_like_quat_rotate(seed):
    q, v = random_quaternion(seed), np.random.default_rng(seed).normal(size=3)
    assert_close(quat_to_matrix(q) @ v, quat_rotate(q, v), 1e-14)


@pytest.mark.parametrize("seed", SEEDS, ids=seed_ids)
def test_quat_rotate_matches_scipy(seed):
    q, v = random_quaternion(seed), np.random.default_rng(seed).normal(size=3)
    assert_close(quat_rotate(q, v), Rotation.from_quat(q).apply(v), 1e-14)


@pytest.mark.parametrize("seed", SEEDS, ids=seed_ids)
def test_rotate_axis_angle_matches_scipy(seed):
    rng = np.random.default_rng(seed)
    v, axis, angle = rng.normal(size=3), rng.normal(size=3), rng.uniform(-4, 4)
    expected = Rotation.from_rotvec(angle * axis / np.linalg.norm(axis)).apply(v)
    assert_close(rotate_axis_angle(v, axis, angle), expected, 1e-14)


def half_turn(axis):
    return Rotation.from_rotvec(math.pi * np.asarray(axis, float) / np.linalg.norm(axis)).as_matrix()


MATRIX_CASES = {
    "identity": np.eye(3),
    "half-turn-x": np.diag([1.0, -1.0, -1.0]),
    "half-turn-y": np.diag([-1.0, 1.0, -1.0]),
    "half-turn-z": np.diag([-1.0, -1.0, 1.0]),
    "half-turn-diagonal": half_turn([1, 1, 0]),
    "half-turn-oblique": half_turn([1, -2, 3]),
    "nearly-half-turn": Rotation.from_rotvec((math.pi - 1e-10) * np.array([0.6, 0.8, 0])).as_matrix(),
    "quarter-turn-z": np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]),
    "tiny-turn": Rotation.from_rotvec([1e-9, -2e-9, 3e-9]).as_matrix(),
    "random": Rotation.from_rotvec([0.3, -1.2, 0.8]).as_matrix(),
    "int-entries": [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
}


@pytest.mark.parametrize("R", MATRIX_CASES.values(), ids=MATRIX_CASES.keys())
def test_matrix_to_quat_is_exact_at_half_turns(R):
    check_matrix_to_quat(matrix_to_quat, np.asarray(R, dtype=float))


AXIS_ANGLE_CASES = {
    "quarter-turn": ([0, 0, 1], math.pi / 2),
    "half-turn": ([1, 2, 2], math.pi),
    "tiny-angle-1e-8": ([1, 0, 0], 1e-8),
    "tiny-angle-1e-12": ([0, 3, 4], 1e-12),
    "tiny-angle-1e-200": ([0, 1, 0], 1e-200),
    "nearly-half-turn": ([2, -1, 2], math.pi - 1e-9),
    "random": ([0.3, -0.5, 0.8], 2.1),
}


@pytest.mark.parametrize("axis, angle", AXIS_ANGLE_CASES.values(), ids=AXIS_ANGLE_CASES.keys())
def test_quat_to_axis_angle_is_accurate_for_all_angles(axis, angle):
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    q = np.append(math.sin(angle / 2) * n, math.cos(angle / 2))
    check_quat_to_axis_angle(quat_to_axis_angle, q, axis, angle)


@pytest.mark.parametrize("axis, angle", AXIS_ANGLE_CASES.values(), ids=AXIS_ANGLE_CASES.keys())
def test_quat_to_axis_angle_flips_negative_w_into_zero_to_pi(axis, angle):
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    q = np.append(math.sin(angle / 2) * n, math.cos(angle / 2))
    check_quat_to_axis_angle(quat_to_axis_angle, -q, axis, angle)


@pytest.mark.parametrize("q", [[0, 0, 0, 1], [0, 0, 0, -1], [0, 0, 0, 5]], ids=["w=1", "w=-1", "w=5"])
def test_quat_to_axis_angle_gives_a_unit_axis_and_zero_for_the_identity(q):
    check_quat_to_axis_angle(quat_to_axis_angle, q, [1, 0, 0], 0.0)


BETWEEN_CASES = {
    "perpendicular": ([1, 0, 0], [0, 1, 0]),
    "any-lengths": ([2, 0, 0], [0, 0, 0.5]),
    "equal": ([1, 2, 3], [1, 2, 3]),
    "parallel-different-lengths": ([1, 2, 3], [3, 6, 9]),
    "antiparallel-x": ([1, 0, 0], [-1, 0, 0]),
    "antiparallel-y": ([0, 2, 0], [0, -1, 0]),
    "antiparallel-z": ([0, 0, 1], [0, 0, -3]),
    "antiparallel-oblique": ([1, 2, 3], [-1, -2, -3]),
    "antiparallel-near-x": ([1, 1e-9, 0], [-1, -1e-9, 0]),
    "nearly-antiparallel": ([1, 0, 0], [-1, 1e-9, 0]),
    "nearly-parallel": ([1, 0, 0], [1, 1e-12, 0]),
    "obtuse": ([1, 0.2, -0.4], [-0.8, 0.5, 0.1]),
}


@pytest.mark.parametrize("u, v", BETWEEN_CASES.values(), ids=BETWEEN_CASES.keys())
def test_rotation_between_takes_the_shortest_arc_even_for_opposite_vectors(u, v):
    check_rotation_between(rotation_between, u, v)


POINT_CASES = {
    "centre": (100, 50, 200, 100),
    "inside": (120, 40, 200, 100),
    "on-the-rim-right": (150, 50, 200, 100),
    "outside-right": (200, 50, 200, 100),
    "outside-corner": (0, 0, 200, 100),
    "top-of-the-ball": (50, 0, 100, 100),
    "y-points-down": (50, 80, 100, 100),
    "far-outside": (-5000, 7000, 300, 200),
    "just-inside-the-rim": (50 + 50 * math.cos(0.3) * (1 - 1e-12), 50 - 50 * math.sin(0.3), 100, 100),
    "float-size": (10.5, 20.25, 31.5, 47.0),
}


@pytest.mark.parametrize("x, y, width, height", POINT_CASES.values(), ids=POINT_CASES.keys())
def test_arcball_point_is_a_unit_vector_inside_and_outside_the_ball(x, y, width, height):
    check_arcball_point(arcball_point, x, y, width, height)


def test_arcball_point_maps_the_top_edge_up():
    assert_close(arcball_point(50, 0, 100, 100), [0, 1, 0], 1e-15)


ARC_CASES = {
    "quarter-arc": ([0, 0, 1], [1, 0, 0]),
    "small-arc": ([0, 0, 1], [0.01, 0, 1]),
    "same-point": ([0.6, 0, 0.8], [0.6, 0, 0.8]),
    "oblique": ([0.2, 0.3, 0.9], [-0.5, 0.1, 0.7]),
    "opposite-rim-points": ([1, 0, 0], [-1, 0, 0]),
}


@pytest.mark.parametrize("p0, p1", ARC_CASES.values(), ids=ARC_CASES.keys())
def test_arcball_quat_turns_twice_the_arc(p0, p1):
    check_arcball_quat_turns_twice_the_arc(arcball_quat, p0, p1)


def test_arcball_update_applies_the_drag_after_the_orientation_at_mouse_down():
    q_down = random_quaternion(7)
    start, current = (120, 80), (160, 60)
    drag = arcball_quat(arcball_point(*start, 200, 200), arcball_point(*current, 200, 200))
    expected = (Rotation.from_quat(drag) * Rotation.from_quat(q_down)).as_quat()
    assert_same_rotation(arcball_update(q_down, start, current, 200, 200), expected)


def test_arcball_update_without_a_drag_keeps_the_orientation():
    q_down = random_quaternion(8)
    assert_same_rotation(arcball_update(q_down, (30, 40), (30, 40), 100, 120), q_down)


BAD_INPUT = {
    "multiply-q1-shape": (quat_multiply, ([1, 2, 3], [0, 0, 0, 1]), "q1"),
    "multiply-q2-nan": (quat_multiply, ([0, 0, 0, 1], [0, np.nan, 0, 1]), "q2"),
    "conjugate-shape": (quat_conjugate, ([[0, 0, 0, 1]],), "q"),
    "axis-zero": (quat_from_axis_angle, ([0, 0, 0], 1.0), "axis"),
    "axis-shape": (quat_from_axis_angle, ([0, 1], 1.0), "axis"),
    "angle-infinite": (quat_from_axis_angle, ([0, 0, 1], np.inf), "angle"),
    "axis-angle-of-zero-q": (quat_to_axis_angle, ([0, 0, 0, 0],), "q"),
    "to-matrix-of-zero-q": (quat_to_matrix, ([0, 0, 0, 0],), "q"),
    "to-matrix-shape": (quat_to_matrix, ([0, 0, 1],), "q"),
    "from-matrix-shape": (matrix_to_quat, (np.eye(4),), "R"),
    "from-matrix-nan": (matrix_to_quat, (np.full((3, 3), np.nan),), "R"),
    "rotate-v-shape": (quat_rotate, ([0, 0, 0, 1], [1, 2]), "v"),
    "rotate-zero-q": (quat_rotate, ([0, 0, 0, 0], [1, 2, 3]), "q"),
    "rodrigues-axis-zero": (rotate_axis_angle, ([1, 0, 0], [0, 0, 0], 1.0), "axis"),
    "rodrigues-v-nan": (rotate_axis_angle, ([np.nan, 0, 0], [0, 0, 1], 1.0), "v"),
    "between-u-zero": (rotation_between, ([0, 0, 0], [1, 0, 0]), "u"),
    "between-v-zero": (rotation_between, ([1, 0, 0], [0, 0, 0]), "v"),
    "point-width-zero": (arcball_point, (1, 1, 0, 100), "width"),
    "point-height-negative": (arcball_point, (1, 1, 100, -5), "height"),
    "point-x-nan": (arcball_point, (np.nan, 1, 100, 100), "x"),
    "arc-p0-zero": (arcball_quat, ([0, 0, 0], [0, 0, 1]), "p0"),
    "arc-p1-shape": (arcball_quat, ([0, 0, 1], [0, 1]), "p1"),
    "update-q-down-zero": (arcball_update, ([0, 0, 0, 0], (1, 1), (2, 2), 10, 10), "q_down"),
    "update-start-shape": (arcball_update, ([0, 0, 0, 1], (1, 1, 1), (2, 2), 10, 10), "start"),
    "update-current-nan": (arcball_update, ([0, 0, 0, 1], (1, 1), (np.nan, 2), 10, 10), "current"),
}


@pytest.mark.parametrize("func, args, argument", BAD_INPUT.values(), ids=BAD_INPUT.keys())
def test_arcball_bad_input_raises_value_error_naming_the_argument(func, args, argument):
    check_raises_value_error(func, args, argument)


def test_arcball_docstring_examples_hold():
    assert doctest.testmod(solutions.arcball, raise_on_error=True).attempted > 0
