"""Published-vector style grids: every Euler triple of {−π, −π/2, 0, π/2}³ in all six orders, and
every normalised quaternion with components in {0, ±1}, through every representation."""

import itertools
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from solutions.arcball import matrix_to_quat, quat_to_axis_angle, quat_to_matrix
from solutions.euler import euler_to_matrix, matrix_to_euler
from solutions.slerp import slerp
from tests.oracles import (
    ORDERS,
    assert_close,
    assert_same_rotation,
    check_matrix_to_euler,
    check_matrix_to_quat,
    check_quat_to_axis_angle,
    check_slerp,
    scipy_matrix,
)

GRID_ANGLES = {"-pi": -math.pi, "-pi/2": -math.pi / 2, "0": 0.0, "pi/2": math.pi / 2}
EULER_GRID = {
    f"{order}({','.join(names)})": (order, [GRID_ANGLES[name] for name in names])
    for order in ORDERS
    for names in itertools.product(GRID_ANGLES, repeat=3)
}


@pytest.mark.parametrize("order, angles", EULER_GRID.values(), ids=EULER_GRID.keys())
def test_euler_grid_round_trips_through_the_matrix(order, angles):
    matrix = euler_to_matrix(angles, order)
    assert_close(matrix, scipy_matrix(angles, order), 1e-15, "matrix")
    check_matrix_to_euler(matrix_to_euler, matrix, order, atol=1e-14)


@pytest.mark.parametrize("order, angles", EULER_GRID.values(), ids=EULER_GRID.keys())
def test_euler_grid_round_trips_through_the_quaternion(order, angles):
    q = matrix_to_quat(euler_to_matrix(angles, order))
    assert_same_rotation(q, Rotation.from_euler(order, angles).as_quat(), 1e-15)
    check_matrix_to_euler(matrix_to_euler, quat_to_matrix(q), order, atol=1e-14)


QUATERNION_GRID = {
    "[" + ",".join(f"{c:+d}" for c in components) + "]": np.array(components) / np.linalg.norm(components)
    for components in itertools.product((-1, 0, 1), repeat=4)
    if any(components)
}


@pytest.mark.parametrize("q", QUATERNION_GRID.values(), ids=QUATERNION_GRID.keys())
def test_quaternion_grid_round_trips_through_the_matrix(q):
    matrix = quat_to_matrix(q)
    assert_close(matrix, Rotation.from_quat(q).as_matrix(), 1e-15, "matrix")
    check_matrix_to_quat(matrix_to_quat, matrix, 1e-15)


def _axis_of(q):
    """The axis of a half turn, signed as q's vector part (q and -q have opposite ones)."""
    return q[:3] / np.linalg.norm(q[:3])


@pytest.mark.parametrize("q", QUATERNION_GRID.values(), ids=QUATERNION_GRID.keys())
def test_quaternion_grid_round_trips_through_axis_angle(q):
    rotvec = Rotation.from_quat(q).as_rotvec()  # angle in [0, π]
    angle = float(np.linalg.norm(rotvec))
    axis = rotvec / angle if angle > 0 else np.array([1.0, 0.0, 0.0])
    check_quat_to_axis_angle(quat_to_axis_angle, q, axis if angle < math.pi else _axis_of(q), angle)


# Generic: its dot product with every grid quaternion is far from 0, so the shorter way is unique.
OTHER = np.array([0.11, 0.23, 0.37, 0.89]) / np.linalg.norm([0.11, 0.23, 0.37, 0.89])
T = [-0.5, 0.0, 0.25, 0.5, 1.0, 1.5]


@pytest.mark.parametrize("q", QUATERNION_GRID.values(), ids=QUATERNION_GRID.keys())
def test_quaternion_grid_slerps_to_a_generic_quaternion(q):
    check_slerp(slerp, q, OTHER, T)


@pytest.mark.parametrize("q", QUATERNION_GRID.values(), ids=QUATERNION_GRID.keys())
def test_quaternion_grid_slerps_to_itself_and_its_negative(q):
    assert_close(slerp(q, q, T), np.tile(q, (len(T), 1)), 1e-15)
    assert_close(slerp(q, -q, T), np.tile(q, (len(T), 1)), 1e-15)
