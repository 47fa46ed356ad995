"""Properties of the rotation references that hold for every input, checked with Hypothesis."""

import math

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from solutions.arcball import (
    arcball_quat,
    quat_from_axis_angle,
    quat_multiply,
    quat_to_matrix,
    rotation_between,
)
from solutions.euler import euler_to_matrix, look_at, orbit_eye, orthonormalize
from solutions.slerp import nlerp, slerp
from tests.oracles import (
    ORDERS,
    assert_unit_quaternion,
    check_arcball_quat_turns_twice_the_arc,
    check_constant_angular_speed,
    check_look_at,
    check_orbit_keeps_the_distance,
    check_product_composes_matrices,
    check_q_and_minus_q_give_one_matrix,
    check_rotation_matrix,
    check_rotation_between,
    check_shortest_path,
    rotation_angle,
)

SETTINGS = settings(deadline=None, max_examples=60)

coordinates = st.floats(-10, 10, allow_nan=False, allow_infinity=False)
angles = st.floats(-2 * math.pi, 2 * math.pi, allow_nan=False, allow_infinity=False)
vectors = st.tuples(coordinates, coordinates, coordinates).map(np.array)
directions = vectors.filter(lambda v: np.linalg.norm(v) > 1e-3)
quaternions = (
    st.tuples(coordinates, coordinates, coordinates, coordinates)
    .map(np.array)
    .filter(lambda q: np.linalg.norm(q) > 1e-3)
    .map(lambda q: q / np.linalg.norm(q))
)
unit_vectors = directions.map(lambda v: v / np.linalg.norm(v))


@SETTINGS
@given(st.tuples(angles, angles, angles), st.sampled_from(ORDERS))
def test_euler_matrices_are_orthonormal_with_det_plus_one(euler_angles, order):
    check_rotation_matrix(euler_to_matrix(euler_angles, order))


@SETTINGS
@given(quaternions)
def test_quaternion_matrices_are_orthonormal_with_det_plus_one(q):
    check_rotation_matrix(quat_to_matrix(q))


@SETTINGS
@given(st.lists(coordinates, min_size=9, max_size=9).map(lambda x: np.reshape(x, (3, 3))))
def test_orthonormalize_gives_a_rotation(M):
    assume(abs(np.linalg.det(M)) > 1e-3 * max(1.0, np.abs(M).max()) ** 3)
    check_rotation_matrix(orthonormalize(M))


@SETTINGS
@given(directions, angles)
def test_axis_angle_quaternions_are_unit(axis, angle):
    assert_unit_quaternion(quat_from_axis_angle(axis, angle))


@SETTINGS
@given(quaternions, quaternions, st.floats(-3, 3))
def test_slerp_and_nlerp_give_unit_quaternions(q0, q1, t):
    assert_unit_quaternion(slerp(q0, q1, t))
    assert_unit_quaternion(nlerp(q0, q1, t))


@SETTINGS
@given(quaternions)
def test_q_and_minus_q_give_one_matrix(q):
    check_q_and_minus_q_give_one_matrix(quat_to_matrix, q)


@SETTINGS
@given(quaternions, quaternions)
def test_matrix_of_a_product_is_the_product_of_the_matrices(q1, q2):
    check_product_composes_matrices(quat_multiply, quat_to_matrix, q1, q2)


@SETTINGS
@given(quaternions, quaternions)
def test_slerp_turns_at_constant_angular_speed(q0, q1):
    check_constant_angular_speed(slerp, q0, q1)


@SETTINGS
@given(quaternions, quaternions)
def test_slerp_takes_the_shortest_path(q0, q1):
    assume(rotation_angle(q0, q1) < math.pi - 1e-3)  # at a half turn both ways are equally short
    check_shortest_path(slerp, q0, q1)


@SETTINGS
@given(unit_vectors, unit_vectors)
def test_arcball_turns_twice_the_arc(p0, p1):
    check_arcball_quat_turns_twice_the_arc(arcball_quat, p0, p1)


@SETTINGS
@given(directions, directions)
def test_rotation_between_turns_u_onto_v_by_the_shortest_arc(u, v):
    check_rotation_between(rotation_between, u, v)


@SETTINGS
@given(vectors, vectors, angles, angles, unit_vectors)
def test_orbit_eye_keeps_the_distance_to_the_target(eye, target, yaw, pitch, up):
    offset = eye - target
    assume(np.linalg.norm(offset) > 1e-2)
    assume(np.linalg.norm(np.cross(offset / np.linalg.norm(offset), up)) > 1e-3)
    check_orbit_keeps_the_distance(orbit_eye, eye, target, yaw, pitch, up)


@SETTINGS
@given(vectors, vectors, unit_vectors)
def test_look_at_maps_the_eye_to_the_origin_and_the_target_onto_minus_z(eye, target, up):
    view = target - eye
    assume(np.linalg.norm(view) > 1e-2)
    assume(np.linalg.norm(np.cross(view / np.linalg.norm(view), up)) > 1e-3)
    check_look_at(look_at, eye, target, up, atol=1e-9)
