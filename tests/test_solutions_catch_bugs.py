"""Proof that the reference tests can fail: each edge case's check rejects a plausible wrong
implementation and accepts the reference.

Every wrong implementation below is the kind of code the edge case exists for (asin at gimbal
lock, the trace alone near half turns, acos for tiny angles, slerp without the sign flip...). The
checks are the very functions the edge-case tests call (from ``tests/oracles.py``), on the very
inputs those tests use.
"""

import math

import numpy as np
import pytest

from solutions import arcball, clipping, euler, slerp
from tests import oracles
from tests.oracles import locked_matrix, scipy_matrix

WINDOW = (0.0, 0.0, 1.0, 1.0)
XMIN, YMIN, XMAX, YMAX = WINDOW


# --- clipping ------------------------------------------------------------------------------


def outcode_boundary_outside(point, window):
    """Counts the window's edges as outside (>= where > belongs)."""
    x, y = point
    xmin, ymin, xmax, ymax = window
    return 8 * (y >= ymax) + 4 * (y <= ymin) + 2 * (x >= xmax) + 1 * (x <= xmin)


def outcode_y_down(point, window):
    """Takes y as pointing down: above the window counts as BOTTOM."""
    x, y = point
    xmin, ymin, xmax, ymax = window
    return 8 * (y < ymin) + 4 * (y > ymax) + 2 * (x > xmax) + 1 * (x < xmin)


def outcode_right(point, window):
    x, y = point
    xmin, ymin, xmax, ymax = window
    return 8 * (y > ymax) + 4 * (y < ymin) + 2 * (x > xmax) + 1 * (x < xmin)


def textbook_cohen_sutherland(p0, p1, window, code=outcode_right, retest=True):
    """Cohen–Sutherland as printed in many books; ``retest=False`` accepts after one clip each."""
    (x0, y0), (x1, y1) = map(float, p0), map(float, p1)
    xmin, ymin, xmax, ymax = window
    c0, c1 = code((x0, y0), window), code((x1, y1), window)
    for _ in range(8):
        if not (c0 | c1):
            return np.array([x0, y0]), np.array([x1, y1])
        if c0 & c1:
            return None
        c = c0 or c1
        if c & 8:
            x, y = x0 + (x1 - x0) * (ymax - y0) / (y1 - y0), ymax
        elif c & 4:
            x, y = x0 + (x1 - x0) * (ymin - y0) / (y1 - y0), ymin
        elif c & 2:
            x, y = xmax, y0 + (y1 - y0) * (xmax - x0) / (x1 - x0)
        else:
            x, y = xmin, y0 + (y1 - y0) * (xmin - x0) / (x1 - x0)
        if c == c0:
            x0, y0, c0 = x, y, code((x, y), window) if retest else 0
        else:
            x1, y1, c1 = x, y, code((x, y), window) if retest else 0
    return None


def clip_line_boundary_outside(p0, p1, window):
    return textbook_cohen_sutherland(p0, p1, window, code=outcode_boundary_outside)


def clip_line_endpoints_swapped(p0, p1, window):
    result = textbook_cohen_sutherland(p0, p1, window)
    return None if result is None else (result[1], result[0])


def clip_line_without_retest(p0, p1, window):
    """Moves each endpoint onto one edge and accepts, never checking the moved point again."""
    return textbook_cohen_sutherland(p0, p1, window, retest=False)


def clip_line_along_unit_direction(p0, p1, window):
    """Liang–Barsky on the unit direction: 0 / 0 for a zero-length segment."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    length = np.linalg.norm(p1 - p0)
    d = (p1 - p0) / length
    lo, hi = 0.0, length
    for axis, bound_lo, bound_hi in ((0, window[0], window[2]), (1, window[1], window[3])):
        ta, tb = (bound_lo - p0[axis]) / d[axis], (bound_hi - p0[axis]) / d[axis]
        lo, hi = max(lo, min(ta, tb)), min(hi, max(ta, tb))
    return None if lo > hi else (p0 + lo * d, p0 + hi * d)


def sutherland_hodgman(vertices, window, out_to_in_crossing=True, crossing_first=True):
    """Sutherland–Hodgman with switches for two classic slips in the outside -> inside case."""
    xmin, ymin, xmax, ymax = window
    edges = [(0, xmin, 1), (0, xmax, -1), (1, ymin, 1), (1, ymax, -1)]
    output = [np.asarray(v, float) for v in vertices]
    for axis, bound, side in edges:
        def inside(p):
            return side * (p[axis] - bound) >= 0

        def crossing(s, p):
            t = (bound - s[axis]) / (p[axis] - s[axis])
            return s + t * (p - s)

        points, output = output, []
        for i, p in enumerate(points):
            s = points[i - 1]
            if inside(p):
                if not inside(s) and out_to_in_crossing and crossing_first:
                    output.append(crossing(s, p))
                output.append(p)
                if not inside(s) and out_to_in_crossing and not crossing_first:
                    output.append(crossing(s, p))
            elif inside(s):
                output.append(crossing(s, p))
    return output


def clip_polygon_crossing_after_p(vertices, window):
    """Outside -> inside adds p before the crossing: the ring turns back on itself."""
    return sutherland_hodgman(vertices, window, crossing_first=False)


def clip_polygon_missing_out_to_in_case(vertices, window):
    return sutherland_hodgman(vertices, window, out_to_in_crossing=False)


def clip_polygon_reversed(vertices, window):
    return sutherland_hodgman(vertices, window)[::-1]


def clip_polygon_rejecting_when_all_vertices_are_outside(vertices, window):
    """Trivially rejects when every vertex is outside, though not all beyond the same edge."""
    if all(clipping.outcode(v, window) for v in vertices):
        return []
    return sutherland_hodgman(vertices, window)


def clip_polygon_by_clipping_its_edges(vertices, window):
    """Clips each edge as a line and joins the visible pieces: no bridges round window corners."""
    output = []
    for i in range(len(vertices)):
        piece = clipping.clip_line(vertices[i - 1], vertices[i], window)
        if piece is not None:
            output.extend(piece)
    return output


# --- euler ---------------------------------------------------------------------------------


def _indices(order):
    return tuple("xyz".index(axis) for axis in order)


def matrix_to_euler_asin(R, order="xyz"):
    """The middle angle by asin of one entry, the outer ones by atan2, nothing at the lock."""
    i, j, k = _indices(order)
    sign = 1.0 if order in ("xyz", "yzx", "zxy") else -1.0
    b = math.asin(-sign * R[k][i]) if abs(R[k][i]) <= 1 else math.nan
    return np.array([math.atan2(sign * R[k][j], R[k][k]), b, math.atan2(sign * R[j][i], R[i][i])])


def matrix_to_euler_without_lock_branch(R, order="xyz"):
    """atan2 for the middle angle, but the outer ones read from entries that vanish at the lock."""
    R = np.asarray(R, float)
    i, j, k = _indices(order)
    sign = 1.0 if order in ("xyz", "yzx", "zxy") else -1.0
    b = math.atan2(-sign * R[k, i], math.hypot(R[i, i], R[j, i]))
    return np.array([math.atan2(sign * R[k, j], R[k, k]), b, math.atan2(sign * R[j, i], R[i, i])])


def matrix_to_euler_positive_angles(R, order="xyz"):
    """Outer angles folded into [0, 2π) instead of [-π, π]."""
    a, b, c = euler.matrix_to_euler(R, order)
    return np.array([a % (2 * math.pi), b, c % (2 * math.pi)])


def matrix_to_euler_xyz_signs(R, order="xyz"):
    """The xyz formulas with the axes permuted but not the signs: right for cyclic orders only."""
    R = np.asarray(R, float)
    i, j, k = _indices(order)
    b = math.atan2(-R[k, i], math.hypot(R[i, i], R[j, i]))
    return np.array([math.atan2(R[k, j], R[k, k]), b, math.atan2(R[j, i], R[i, i])])


def euler_to_matrix_intrinsic(angles, order="xyz"):
    """The turns composed in reverse (about the moving axes)."""
    first, second, third = (euler._axis_rotation(axis, angle) for axis, angle in zip(order, angles))
    return first @ second @ third


def is_gimbal_lock_without_mod_pi(angles, order="xyz", tol=1e-6):
    return bool(abs(abs(angles[1]) - math.pi / 2) <= tol)


def look_at_unchecked(eye, target, up):
    """gluLookAt's construction with no check of its arguments."""
    eye, target, up = (np.asarray(x, float) for x in (eye, target, up))
    f = (target - eye) / np.linalg.norm(target - eye)
    s = np.cross(f, up) / np.linalg.norm(np.cross(f, up))
    u = np.cross(s, f)
    view = np.eye(4)
    view[:3, :3] = [s, u, -f]
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def look_at_side_not_normalised(eye, target, up):
    """Uses f × up as the side axis without normalising it (fine only for up ⊥ f, |up| = 1)."""
    eye, target, up = (np.asarray(x, float) for x in (eye, target, up))
    f = (target - eye) / np.linalg.norm(target - eye)
    s = np.cross(f, up)
    view = np.eye(4)
    view[:3, :3] = [s, np.cross(s, f), -f]
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def orbit_eye_pitch_about_the_old_right_axis(eye, target, yaw, pitch, up=(0, 1, 0)):
    eye, target, up = (np.asarray(x, float) for x in (eye, target, up))
    up = up / np.linalg.norm(up)
    right = np.cross(target - eye, up)
    right /= np.linalg.norm(right)
    offset = arcball.rotate_axis_angle(eye - target, up, yaw)
    return target + arcball.rotate_axis_angle(offset, right, pitch)


def orthonormalize_projecting_the_third_column(R):
    """Gram–Schmidt on all three columns: a reflection stays a reflection (det -1)."""
    R = np.asarray(R, float)
    basis = []
    for column in R.T:
        rest = column - sum(np.dot(column, b) * b for b in basis)
        basis.append(rest / np.linalg.norm(rest))
    return np.column_stack(basis)


# --- arcball -------------------------------------------------------------------------------


def matrix_to_quat_trace_only(R):
    """Always starts from w = sqrt(1 + trace) / 2, which is 0 at a half turn."""
    R = np.asarray(R, float)
    w = math.sqrt(max(1 + np.trace(R), 0)) / 2
    q = np.array([(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
                  (R[1, 0] - R[0, 1]) / (4 * w), w])
    return q / np.linalg.norm(q)


def quat_to_axis_angle_acos(q):
    """The angle as 2 acos(w): w rounds to 1 for tiny angles."""
    q = np.asarray(q, float) / np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    angle = 2 * math.acos(min(q[3], 1.0))
    s = np.linalg.norm(q[:3])
    return (q[:3] / s if s > 0 else np.array([1.0, 0, 0])), float(angle)


def quat_to_axis_angle_no_sign_flip(q):
    q = np.asarray(q, float) / np.linalg.norm(q)
    s = np.linalg.norm(q[:3])
    return (q[:3] / s if s > 0 else np.array([1.0, 0, 0])), 2 * math.atan2(s, q[3])


def quat_to_axis_angle_identity_unhandled(q):
    q = np.asarray(q, float) / np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    s = np.linalg.norm(q[:3])
    return q[:3] / s, 2 * math.atan2(s, q[3])


def quat_from_axis_angle_unchecked(axis, angle):
    n = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.append(math.sin(angle / 2) * n, math.cos(angle / 2))


def rotation_between_half_vector(u, v):
    """normalize([u × v, 1 + u · v]) for unit u, v: 0 / 0 for opposite vectors."""
    u, v = (np.asarray(x, float) / np.linalg.norm(x) for x in (u, v))
    q = np.append(np.cross(u, v), 1 + np.dot(u, v))
    return q / np.linalg.norm(q)


def rotation_between_fixed_perpendicular(u, v):
    """For opposite vectors, a half turn about u × x̂: zero when u is along x."""
    u, v = (np.asarray(x, float) / np.linalg.norm(x) for x in (u, v))
    if np.dot(u, v) < -1 + 1e-12:
        axis = np.cross(u, [1.0, 0, 0])
        return np.append(axis / np.linalg.norm(axis), 0.0)
    return rotation_between_half_vector(u, v)


def arcball_point_rim_not_normalised(x, y, width, height):
    m = min(width, height)
    sx, sy = (2 * x - width) / m, (height - 2 * y) / m
    return np.array([sx, sy, math.sqrt(max(0.0, 1 - sx * sx - sy * sy))])


def arcball_point_y_not_flipped(x, y, width, height):
    return arcball.arcball_point(x, height - y, width, height)


def arcball_quat_single_arc(p0, p1):
    """The shortest-arc turn from p0 to p1: once the arc, not twice."""
    return arcball.rotation_between(p0, p1)


def quat_multiply_other_order(q1, q2):
    return arcball.quat_multiply(q2, q1)


def quat_to_matrix_for_row_vectors(q):
    """The seed slide's matrix, which is for row vectors: the transpose."""
    return arcball.quat_to_matrix(q).T


# --- slerp ---------------------------------------------------------------------------------


def _unit(q):
    q = np.asarray(q, float)
    return q / np.linalg.norm(q)


def slerp_textbook(q0, q1, t, flip=True, clamp=False, outer_order="t-first"):
    """(sin((1 - t) Ω) q0 + sin(t Ω) q1) / sin Ω with Ω = acos(q0 · q1): no small-angle guard."""
    q0, q1 = _unit(q0), _unit(q1)
    if flip and np.dot(q0, q1) < 0:
        q1 = -q1
    t = np.clip(t, 0, 1) if clamp else np.asarray(t, float)
    omega = math.acos(max(-1.0, min(1.0, float(np.dot(q0, q1)))))
    w0, w1 = np.sin((1 - t) * omega) / math.sin(omega), np.sin(t * omega) / math.sin(omega)
    if outer_order == "t-first":
        return np.multiply.outer(w0, q0) + np.multiply.outer(w1, q1)
    return np.multiply.outer(q0, w0) + np.multiply.outer(q1, w1)


def slerp_without_sign_flip(q0, q1, t):
    return slerp_textbook(q0, q1, t, flip=False)


def slerp_clamping_t(q0, q1, t):
    return slerp_textbook(q0, q1, t, clamp=True)


def slerp_components_first(q0, q1, t):
    """Returns (4, n) for an array t."""
    return slerp_textbook(q0, q1, t, outer_order="components-first")


def slerp_by_lerp(q0, q1, t):
    """Linear interpolation, not normalised."""
    q0, q1 = _unit(q0), _unit(q1)
    if np.dot(q0, q1) < 0:
        q1 = -q1
    return np.multiply.outer(1 - np.asarray(t, float), q0) + np.multiply.outer(t, q1)


def slerp_by_nlerp(q0, q1, t):
    return np.array([slerp.nlerp(q0, q1, value) for value in np.atleast_1d(t)]).reshape(np.shape(t) + (4,))


# --- the cases -----------------------------------------------------------------------------

Q0 = _unit([0.1, -0.3, 0.2, 0.9])
Q1 = _unit([0.5, 0.4, -0.6, 0.3])
Q_FAR = _unit([-0.6, 0.1, 0.7, -0.2])  # Q0 · Q_FAR < 0
NEARLY_HALF_TURN = oracles.Rotation.from_rotvec((math.pi - 1e-7) * np.array([0.6, 0.8, 0])).as_matrix()
NUDGED_LOCK = locked_matrix(0.4, -1.1, "xyz", 1)
NUDGED_LOCK[2, 0] = np.nextafter(NUDGED_LOCK[2, 0], -2.0)
RANDOM_ANGLES = [-0.7, 0.3, -2.1]
TINY = 1e-12
TINY_Q = np.array([math.sin(TINY / 2), 0, 0, math.cos(TINY / 2)])
QUARTER_Q = np.array([0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)])

# id -> (check, wrong implementation, reference, the check's other arguments)
CASES = {
    # clipping
    "outcode-boundary-counted-outside": (
        oracles.check_outcode, outcode_boundary_outside, clipping.outcode, ((1, 0.5), WINDOW, 0)),
    "outcode-y-pointing-down": (
        oracles.check_outcode, outcode_y_down, clipping.outcode, ((0.5, 1.5), WINDOW, 8)),
    "clip-line-along-an-edge-boundary-outside": (
        oracles.check_clip_line, clip_line_boundary_outside, clipping.clip_line, ((-1, 0), (2, 0), WINDOW)),
    "clip-line-endpoints-swapped": (
        oracles.check_clip_line, clip_line_endpoints_swapped, clipping.clip_line,
        ((-1, 0.5), (2, 0.5), WINDOW)),
    "clip-line-passing-outside-a-corner-without-retest": (
        oracles.check_clip_line, clip_line_without_retest, clipping.clip_line,
        ((-1, 0.5), (0.5, -1), WINDOW)),
    "clip-line-zero-length-divides-by-zero": (
        oracles.check_clip_line, clip_line_along_unit_direction, clipping.clip_line,
        ((1, 0.5), (1, 0.5), WINDOW)),
    "clip-polygon-crossing-added-after-the-vertex": (
        oracles.check_clip_polygon, clip_polygon_crossing_after_p, clipping.clip_polygon,
        ([(-0.5, -0.5), (1.5, -0.5), (0.5, 1.5)], WINDOW)),
    "clip-polygon-missing-the-out-to-in-crossing": (
        oracles.check_clip_polygon, clip_polygon_missing_out_to_in_case, clipping.clip_polygon,
        ([(-1, -1), (0.5, -1), (0.5, 0.5), (-1, 0.5)], WINDOW)),
    "clip-polygon-orientation-reversed": (
        oracles.check_clip_polygon, clip_polygon_reversed, clipping.clip_polygon,
        ([(-1, -1), (0.5, -1), (0.5, 0.5), (-1, 0.5)], WINDOW)),
    "clip-polygon-concave-without-bridges": (
        oracles.check_clip_polygon, clip_polygon_by_clipping_its_edges, clipping.clip_polygon,
        ([(0.5, 0.5), (-1, 0.4), (-1, -1), (0.4, -1)], WINDOW)),
    "clip-polygon-covering-the-window-rejected": (
        oracles.check_clip_polygon, clip_polygon_rejecting_when_all_vertices_are_outside,
        clipping.clip_polygon, ([(-1, -1), (2, -1), (2, 2), (-1, 2)], WINDOW)),
    "clip-polygon-covering-the-window-without-bridges": (
        oracles.check_clip_polygon, clip_polygon_by_clipping_its_edges, clipping.clip_polygon,
        ([(-1, -1), (2, -1), (2, 2), (-1, 2)], WINDOW)),
    # euler
    "euler-to-matrix-intrinsic": (
        oracles.check_euler_to_matrix, euler_to_matrix_intrinsic, euler.euler_to_matrix,
        (RANDOM_ANGLES, "zxy")),
    "matrix-to-euler-asin-past-one-is-nan": (
        oracles.check_matrix_to_euler, matrix_to_euler_asin, euler.matrix_to_euler, (NUDGED_LOCK, "xyz")),
    "matrix-to-euler-exact-lock-unhandled": (
        oracles.check_matrix_to_euler, matrix_to_euler_without_lock_branch, euler.matrix_to_euler,
        (locked_matrix(0.4, -1.1, "yzx", -1), "yzx")),
    "matrix-to-euler-angles-outside-the-ranges": (
        oracles.check_matrix_to_euler, matrix_to_euler_positive_angles, euler.matrix_to_euler,
        (scipy_matrix(RANDOM_ANGLES, "xyz"), "xyz")),
    "matrix-to-euler-cyclic-signs-for-every-order": (
        oracles.check_matrix_to_euler, matrix_to_euler_xyz_signs, euler.matrix_to_euler,
        (scipy_matrix(RANDOM_ANGLES, "xzy"), "xzy")),
    "is-gimbal-lock-without-mod-pi": (
        oracles.check_is_gimbal_lock, is_gimbal_lock_without_mod_pi, euler.is_gimbal_lock,
        ([0, 3 * math.pi / 2, 0], "xyz", True)),
    "look-at-eye-equals-target-unchecked": (
        oracles.check_raises_value_error, look_at_unchecked, euler.look_at,
        (([1, 2, 3], [1, 2, 3], [0, 1, 0]), "eye")),
    "look-at-up-parallel-unchecked": (
        oracles.check_raises_value_error, look_at_unchecked, euler.look_at,
        (([0, 0, 0], [0, 5, 0], [0, 2, 0]), "up")),
    "look-at-side-axis-not-normalised": (
        oracles.check_look_at, look_at_side_not_normalised, euler.look_at,
        ([0, 0, 5], [0, 0, 0], [0, 3, 4])),
    "orbit-eye-pitch-about-the-old-right-axis": (
        oracles.check_orbit_eye, orbit_eye_pitch_about_the_old_right_axis, euler.orbit_eye,
        ([1, 2, 3], [0.5, -1, 0], 0.7, -0.4, [0, 1, 0])),
    "orthonormalize-reflection-keeps-det-minus-one": (
        oracles.check_orthonormalize, orthonormalize_projecting_the_third_column, euler.orthonormalize,
        (np.diag([1.0, 1.0, -1.0]),)),
    # arcball
    "matrix-to-quat-trace-only-at-a-half-turn": (
        oracles.check_matrix_to_quat, matrix_to_quat_trace_only, arcball.matrix_to_quat,
        (np.diag([1.0, -1.0, -1.0]),)),
    "matrix-to-quat-trace-only-near-a-half-turn": (
        oracles.check_matrix_to_quat, matrix_to_quat_trace_only, arcball.matrix_to_quat,
        (NEARLY_HALF_TURN,)),
    "quat-to-axis-angle-acos-for-a-tiny-angle": (
        oracles.check_quat_to_axis_angle, quat_to_axis_angle_acos, arcball.quat_to_axis_angle,
        (TINY_Q, [1, 0, 0], TINY)),
    "quat-to-axis-angle-without-the-sign-flip": (
        oracles.check_quat_to_axis_angle, quat_to_axis_angle_no_sign_flip, arcball.quat_to_axis_angle,
        (-QUARTER_Q, [0, 0, 1], math.pi / 2)),
    "quat-to-axis-angle-identity-divides-by-zero": (
        oracles.check_quat_to_axis_angle, quat_to_axis_angle_identity_unhandled,
        arcball.quat_to_axis_angle, ([0, 0, 0, 1], [1, 0, 0], 0.0)),
    "quat-from-axis-angle-zero-axis-unchecked": (
        oracles.check_raises_value_error, quat_from_axis_angle_unchecked, arcball.quat_from_axis_angle,
        (([0, 0, 0], 1.0), "axis")),
    "rotation-between-opposite-half-vector": (
        oracles.check_rotation_between, rotation_between_half_vector, arcball.rotation_between,
        ([1, 2, 3], [-1, -2, -3])),
    "rotation-between-opposite-fixed-perpendicular": (
        oracles.check_rotation_between, rotation_between_fixed_perpendicular, arcball.rotation_between,
        ([1, 0, 0], [-1, 0, 0])),
    "arcball-point-outside-the-ball-not-normalised": (
        oracles.check_arcball_point, arcball_point_rim_not_normalised, arcball.arcball_point,
        (200, 50, 200, 100)),
    "arcball-point-y-not-flipped": (
        oracles.check_arcball_point, arcball_point_y_not_flipped, arcball.arcball_point, (50, 80, 100, 100)),
    "arcball-quat-single-arc": (
        oracles.check_arcball_quat_turns_twice_the_arc, arcball_quat_single_arc, arcball.arcball_quat,
        ([0, 0, 1], [0.6, 0, 0.8])),
    "quat-multiply-other-order": (
        lambda multiply, q1, q2: oracles.check_product_composes_matrices(
            multiply, arcball.quat_to_matrix, q1, q2),
        quat_multiply_other_order, arcball.quat_multiply, (Q0, Q1)),
    "quat-to-matrix-for-row-vectors": (
        lambda to_matrix, q1, q2: oracles.check_product_composes_matrices(
            arcball.quat_multiply, to_matrix, q1, q2),
        quat_to_matrix_for_row_vectors, arcball.quat_to_matrix, (Q0, Q1)),
    # slerp
    "slerp-without-sign-flip-takes-the-long-way": (
        oracles.check_shortest_path, slerp_without_sign_flip, slerp.slerp, (Q0, Q_FAR)),
    "slerp-without-sign-flip-at-minus-q0": (
        oracles.check_slerp, slerp_without_sign_flip, slerp.slerp, (Q0, -Q0, 0.4)),
    "slerp-without-small-angle-guard": (
        oracles.check_slerp, slerp_textbook, slerp.slerp, (Q0, Q0, 0.4)),
    "slerp-clamping-t": (
        oracles.check_slerp, slerp_clamping_t, slerp.slerp, (Q0, Q1, 1.5)),
    "slerp-array-t-transposed": (
        oracles.check_slerp, slerp_components_first, slerp.slerp, (Q0, Q1, [0.0, 0.5, 1.0])),
    "slerp-not-normalised": (
        oracles.check_slerp, slerp_by_lerp, slerp.slerp, (Q0, Q1, 0.3)),
    "slerp-at-the-speed-of-nlerp": (
        oracles.check_constant_angular_speed, slerp_by_nlerp, slerp.slerp, (Q0, Q1)),
}


@pytest.mark.parametrize("check, wrong, reference, args", CASES.values(), ids=CASES.keys())
def test_check_rejects_the_wrong_implementation(check, wrong, reference, args):
    with pytest.raises(AssertionError):
        check(wrong, *args)


@pytest.mark.parametrize("check, wrong, reference, args", CASES.values(), ids=CASES.keys())
def test_check_accepts_the_reference(check, wrong, reference, args):
    check(reference, *args)
