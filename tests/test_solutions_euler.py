"""The euler reference against SciPy's Rotation in all six orders, at and near gimbal lock, and the
camera functions (look_at, orbit_eye, orthonormalize)."""

import doctest
import math

import numpy as np
import pytest

import solutions.euler
from solutions.euler import (
    euler_to_matrix,
    is_gimbal_lock,
    look_at,
    matrix_to_euler,
    orbit_eye,
    orthonormalize,
    rotation_x,
    rotation_y,
    rotation_z,
)
from tests.oracles import (
    ORDERS,
    assert_close,
    check_euler_to_matrix,
    check_is_gimbal_lock,
    check_look_at,
    check_matrix_to_euler,
    check_orbit_eye,
    check_orthonormalize,
    check_raises_value_error,
    locked_matrix,
    scipy_matrix,
)

HALF_PI = math.pi / 2


@pytest.mark.parametrize(
    "rotation, axis", [(rotation_x, "x"), (rotation_y, "y"), (rotation_z, "z")], ids=["x", "y", "z"]
)
@pytest.mark.parametrize("theta", [0, 0.3, -1.2, math.pi, 2], ids=lambda t: f"theta={t}")
def test_axis_rotation_matches_scipy(rotation, axis, theta):
    assert_close(rotation(theta), scipy_matrix([theta], axis), 1e-15, "matrix")


def test_rotation_x_turns_y_onto_z_counter_clockwise():
    assert_close(rotation_x(HALF_PI) @ [0, 1, 0], [0, 0, 1], 1e-15)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("seed", range(8), ids=lambda seed: f"seed-{seed}")
def test_euler_to_matrix_matches_scipy_extrinsic(order, seed):
    angles = np.random.default_rng(seed).uniform(-math.pi, math.pi, 3)
    check_euler_to_matrix(euler_to_matrix, angles, order)


def test_euler_to_matrix_xyz_is_rz_ry_rx():
    assert_close(euler_to_matrix([0.1, 0.2, 0.3]), rotation_z(0.3) @ rotation_y(0.2) @ rotation_x(0.1))


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("seed", range(8), ids=lambda seed: f"seed-{seed}")
def test_matrix_to_euler_rebuilds_random_matrices(order, seed):
    angles = np.random.default_rng(seed).uniform(-math.pi, math.pi, 3)
    angles[1] /= 2
    check_matrix_to_euler(matrix_to_euler, scipy_matrix(angles, order), order, atol=1e-13)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("seed", range(5), ids=lambda seed: f"seed-{seed}")
def test_matrix_to_euler_returns_the_angles_away_from_gimbal_lock(order, seed):
    angles = np.random.default_rng(seed).uniform(-math.pi, math.pi, 3)
    angles[1] = np.clip(angles[1] / 2, -1.4, 1.4)
    assert_close(matrix_to_euler(scipy_matrix(angles, order), order), angles, 1e-12, "angles")


# The middle angle at ±π/2 and moved towards 0 by a small offset.
NEAR_LOCK = {f"{name}-pi/2-by-{offset:g}": sign * (HALF_PI - offset)
             for name, sign in (("plus", 1), ("minus", -1)) for offset in (0, 1e-15, 1e-12, 1e-9, 1e-6)}


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("middle", NEAR_LOCK.values(), ids=NEAR_LOCK.keys())
def test_matrix_to_euler_rebuilds_matrices_at_and_near_gimbal_lock(order, middle):
    matrix = scipy_matrix([0.7, middle, -2.1], order)
    check_matrix_to_euler(matrix_to_euler, matrix, order, atol=1e-13)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("sign", [1, -1], ids=["plus-pi/2", "minus-pi/2"])
def test_matrix_to_euler_handles_exactly_locked_matrices(order, sign):
    check_matrix_to_euler(matrix_to_euler, locked_matrix(0.4, -1.1, order, sign), order, atol=1e-13)


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("sign", [1, -1], ids=["plus-pi/2", "minus-pi/2"])
def test_matrix_to_euler_is_finite_when_rounding_pushes_an_entry_past_one(order, sign):
    matrix = locked_matrix(0.4, -1.1, order, sign)
    i, _, k = ("xyz".index(axis) for axis in order)
    matrix[k, i] = np.nextafter(matrix[k, i], 2 * matrix[k, i])  # |entry| a little above 1
    check_matrix_to_euler(matrix_to_euler, matrix, order, atol=1e-13)


@pytest.mark.parametrize("order", ORDERS)
def test_matrix_to_euler_folds_half_turns_into_the_ranges(order):
    check_matrix_to_euler(matrix_to_euler, scipy_matrix([math.pi, 0, -math.pi], order), order)


GIMBAL_CASES = {
    "plus-pi/2": ([0.3, HALF_PI, 1.0], True),
    "minus-pi/2": ([0.3, -HALF_PI, 1.0], True),
    "three-pi/2": ([0, 3 * HALF_PI, 0], True),
    "minus-five-pi/2": ([0, -5 * HALF_PI, 0], True),
    "within-tol": ([0, HALF_PI - 5e-7, 0], True),
    "beyond-tol": ([0, HALF_PI - 2e-6, 0], False),
    "zero": ([0, 0, 0], False),
    "pi": ([1, math.pi, 1], False),
    "outer-angles-pi/2": ([HALF_PI, 0.2, HALF_PI], False),
}


@pytest.mark.parametrize("order", ["xyz", "zyx"])
@pytest.mark.parametrize("angles, expected", GIMBAL_CASES.values(), ids=GIMBAL_CASES.keys())
def test_is_gimbal_lock_checks_the_middle_angle_mod_pi(angles, expected, order):
    check_is_gimbal_lock(is_gimbal_lock, angles, order, expected)


def test_is_gimbal_lock_uses_the_given_tolerance():
    assert is_gimbal_lock([0, HALF_PI + 0.01, 0], "xyz", tol=0.02) is True


LOOK_AT_CASES = {
    "down-minus-z": ([0, 0, 5], [0, 0, 0], [0, 1, 0]),
    "from-the-side": ([3, 0, 0], [0, 0, 0], [0, 1, 0]),
    "oblique": ([1, 2, 3], [-2, 0.5, 1], [0, 1, 0]),
    "up-not-perpendicular": ([0, 0, 5], [0, 0, 0], [0, 3, 4]),
    "up-along-z": ([1, 1, 1], [4, 2, 0], [0, 0, 1]),
    "target-far-away": ([0, 0, 0], [1e6, 2e5, -3e6], [0, 1, 0]),
    "int-coordinates": ([2, 2, 2], [0, 0, 0], [0, 1, 0]),
}


@pytest.mark.parametrize("eye, target, up", LOOK_AT_CASES.values(), ids=LOOK_AT_CASES.keys())
def test_look_at_maps_eye_to_origin_and_target_onto_minus_z(eye, target, up):
    check_look_at(look_at, eye, target, up)


def test_look_at_matches_glu_look_at():
    # gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0): a translation by -5 along z.
    expected = np.eye(4)
    expected[2, 3] = -5
    assert_close(look_at([0, 0, 5], [0, 0, 0], [0, 1, 0]), expected, 1e-15)


ORBIT_CASES = {
    "yaw-quarter": ([0, 0, 5], [0, 0, 0], HALF_PI, 0, [0, 1, 0]),
    "pitch-only": ([0, 0, 5], [0, 0, 0], 0, 0.5, [0, 1, 0]),
    "yaw-then-pitch": ([1, 2, 3], [0.5, -1, 0], 0.7, -0.4, [0, 1, 0]),
    "up-z": ([4, 0, 1], [0, 0, 0], -1.1, 0.3, [0, 0, 2]),
    "over-the-pole": ([0, 0, 5], [0, 0, 0], 0, HALF_PI, [0, 1, 0]),
}


@pytest.mark.parametrize("eye, target, yaw, pitch, up", ORBIT_CASES.values(), ids=ORBIT_CASES.keys())
def test_orbit_eye_yaws_about_up_then_pitches_about_the_right_axis(eye, target, yaw, pitch, up):
    check_orbit_eye(orbit_eye, eye, target, yaw, pitch, up)


def test_orbit_eye_positive_yaw_follows_the_right_hand_rule():
    assert_close(orbit_eye([0, 0, 5], [0, 0, 0], HALF_PI, 0), [5, 0, 0], 1e-12)


ORTHO_CASES = {
    "identity": np.eye(3),
    "drifted-rotation": scipy_matrix([0.3, -0.2, 1.0], "xyz") + 1e-3 * np.arange(9).reshape(3, 3),
    "scaled-columns": np.diag([2.0, 3.0, 0.5]),
    "sheared": [[1, 0.5, 0.2], [0, 1, 0.3], [0, 0, 1]],
    "reflection": np.diag([1.0, 1.0, -1.0]),
    "int-entries": [[2, 1, 0], [0, 1, 0], [0, 0, 3]],
}


@pytest.mark.parametrize("M", ORTHO_CASES.values(), ids=ORTHO_CASES.keys())
def test_orthonormalize_is_gram_schmidt_on_columns_with_det_plus_one(M):
    check_orthonormalize(orthonormalize, M)


BAD_INPUT = {
    "theta-array": (rotation_x, ([1, 2],), "theta"),
    "theta-nan": (rotation_y, (np.nan,), "theta"),
    "theta-text": (rotation_z, ("a",), "theta"),
    "angles-wrong-shape": (euler_to_matrix, ([1, 2], "xyz"), "angles"),
    "angles-infinite": (euler_to_matrix, ([1, np.inf, 2], "xyz"), "angles"),
    "order-proper-euler": (euler_to_matrix, ([1, 2, 3], "xyx"), "order"),
    "order-upper-case": (euler_to_matrix, ([1, 2, 3], "XYZ"), "order"),
    "order-not-a-string": (matrix_to_euler, (np.eye(3), 3), "order"),
    "R-wrong-shape": (matrix_to_euler, (np.eye(4), "xyz"), "R"),
    "R-nan": (matrix_to_euler, (np.full((3, 3), np.nan), "xyz"), "R"),
    "gimbal-angles-wrong-shape": (is_gimbal_lock, ([1, 2, 3, 4], "xyz"), "angles"),
    "gimbal-order": (is_gimbal_lock, ([1, 2, 3], "abc"), "order"),
    "eye-equals-target": (look_at, ([1, 2, 3], [1, 2, 3], [0, 1, 0]), "eye"),
    "up-parallel": (look_at, ([0, 0, 0], [0, 5, 0], [0, 2, 0]), "up"),
    "up-antiparallel": (look_at, ([0, 0, 0], [0, 5, 0], [0, -1, 0]), "up"),
    "up-zero": (look_at, ([0, 0, 5], [0, 0, 0], [0, 0, 0]), "up"),
    "eye-wrong-shape": (look_at, ([0, 0], [0, 0, 0], [0, 1, 0]), "eye"),
    "target-nan": (look_at, ([0, 0, 1], [0, np.nan, 0], [0, 1, 0]), "target"),
    "orbit-view-parallel-to-up": (orbit_eye, ([0, 5, 0], [0, 0, 0], 0.1, 0.2), "up"),
    "orbit-eye-equals-target": (orbit_eye, ([1, 1, 1], [1, 1, 1], 0.1, 0.2), "eye"),
    "orbit-yaw-nan": (orbit_eye, ([0, 0, 5], [0, 0, 0], np.nan, 0.2), "yaw"),
    "orbit-pitch-array": (orbit_eye, ([0, 0, 5], [0, 0, 0], 0.1, [0.2, 0.3]), "pitch"),
    "orthonormalize-singular": (orthonormalize, (np.zeros((3, 3)),), "R"),
    "orthonormalize-rank-two": (orthonormalize, ([[1, 2, 3], [4, 5, 6], [7, 8, 9]],), "R"),
    "orthonormalize-equal-columns": (orthonormalize, ([[1, 1, 0], [0, 0, 0], [0, 0, 1]],), "R"),
    "orthonormalize-wrong-shape": (orthonormalize, (np.eye(2),), "R"),
}


@pytest.mark.parametrize("func, args, argument", BAD_INPUT.values(), ids=BAD_INPUT.keys())
def test_euler_bad_input_raises_value_error_naming_the_argument(func, args, argument):
    check_raises_value_error(func, args, argument)


def test_return_types_are_float_arrays_and_bool():
    assert matrix_to_euler(np.eye(3)).dtype == float
    assert euler_to_matrix([0, 0, 0]).dtype == float
    assert type(is_gimbal_lock([0, 0, 0])) is bool


def test_euler_docstring_examples_hold():
    assert doctest.testmod(solutions.euler, raise_on_error=True).attempted > 0
