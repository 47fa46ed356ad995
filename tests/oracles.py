"""Independent answers and the shared checks of the reference solutions' tests.

The oracles (a Liang–Barsky line clipper, SciPy's rotations, Shapely's polygons) are written
without the kit's code. Each ``check_*`` takes the function under test first, then one case, and
raises ``AssertionError`` saying what is wrong; it returns nothing when the answer is right. The
edge-case tests run them on the reference solutions, and ``test_solutions_catch_bugs.py`` runs the
same checks on plausible wrong implementations to prove that they can fail.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from scipy.spatial.transform import Rotation
from shapely.geometry import Polygon, box

ORDERS = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx")

#: Tolerance on rebuilt matrices and rotated vectors: a correct answer is within rounding of it.
TIGHT = 1e-12


def call(func, *args):
    """``func(*args)``, with any exception it raises turned into a failed assertion."""
    try:
        with np.errstate(all="ignore"):
            return func(*args)
    except Exception as exc:  # an implementation that crashes fails the check
        raise AssertionError(f"{getattr(func, '__name__', func)}{args!r} raised {exc!r}") from exc


def check_raises_value_error(func, args, argument):
    """``func(*args)`` raises ``ValueError`` and the message names ``argument``."""
    try:
        with np.errstate(all="ignore"):
            func(*args)
    except ValueError as exc:
        assert argument in str(exc), f"the message {str(exc)!r} does not name {argument!r}"
        return
    except Exception as exc:
        raise AssertionError(f"expected ValueError naming {argument!r}, got {exc!r}") from exc
    raise AssertionError(f"expected ValueError naming {argument!r}, nothing was raised")


def assert_close(actual, expected, atol=TIGHT, what="value"):
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape}, expected {expected.shape}"
    assert np.all(np.isfinite(actual)), f"{what}: not finite: {actual}"
    error = float(np.max(np.abs(actual - expected))) if actual.size else 0.0
    assert error <= atol, f"{what}: off by {error:.3g} (> {atol:g}): {actual} vs {expected}"


def assert_unit_quaternion(q, atol=TIGHT):
    q = np.asarray(q, dtype=float)
    assert q.shape == (4,), f"quaternion of shape {q.shape}"
    assert np.all(np.isfinite(q)), f"quaternion not finite: {q}"
    assert abs(np.linalg.norm(q) - 1) <= atol, f"quaternion of norm {np.linalg.norm(q)!r}"


def assert_same_rotation(q, expected, atol=TIGHT):
    """q equals expected or -expected (one rotation)."""
    assert_unit_quaternion(q)
    q, expected = np.asarray(q, float), np.asarray(expected, float)
    error = min(np.max(np.abs(q - expected)), np.max(np.abs(q + expected)))
    assert error <= atol, f"quaternion {q} is not ±{expected} (off by {error:.3g})"


# --- clipping -------------------------------------------------------------------------------


def liang_barsky(p0, p1, window):
    """The visible part of segment p0–p1, by Liang–Barsky: ``None`` or ``(q0, q1)``.

    The segment is ``p0 + t (p1 - p0)``, t in [0, 1]; each window edge bounds t from one side.
    """
    (x0, y0), (x1, y1) = np.asarray(p0, float), np.asarray(p1, float)
    xmin, ymin, xmax, ymax = window
    dx, dy = x1 - x0, y1 - y0
    t_enter, t_leave = 0.0, 1.0
    for p, q in ((-dx, x0 - xmin), (dx, xmax - x0), (-dy, y0 - ymin), (dy, ymax - y0)):
        if p == 0:
            if q < 0:
                return None
            continue
        t = q / p
        if p < 0:
            t_enter = max(t_enter, t)
        else:
            t_leave = min(t_leave, t)
    if t_enter > t_leave:
        return None
    return (np.array([x0 + t_enter * dx, y0 + t_enter * dy]),
            np.array([x0 + t_leave * dx, y0 + t_leave * dy]))


def check_outcode(outcode, point, window, expected):
    code = call(outcode, point, window)
    assert type(code) is int, f"outcode returned {type(code).__name__}, not int"
    assert code == expected, f"outcode{tuple(point)} = {code:04b}, expected {expected:04b}"


def check_clip_line(clip_line, p0, p1, window, atol=1e-12):
    """The visible part matches Liang–Barsky, in the direction p0 -> p1, inside the window."""
    expected = liang_barsky(p0, p1, window)
    returned = call(clip_line, p0, p1, window)
    touches = expected is not None and np.allclose(expected[0], expected[1], atol=atol, rtol=0)
    if expected is None or (touches and returned is None):
        assert returned is None, f"clip_line{(p0, p1)} = {returned}, expected None"
        return
    assert returned is not None, f"clip_line{(p0, p1)} = None, expected {expected}"
    assert isinstance(returned, tuple) and len(returned) == 2, f"not a pair: {returned!r}"
    q0, q1 = returned
    assert_close(q0, expected[0], atol, "q0 (the end nearer p0)")
    assert_close(q1, expected[1], atol, "q1 (the end nearer p1)")
    xmin, ymin, xmax, ymax = window
    for q in returned:
        assert xmin <= q[0] <= xmax and ymin <= q[1] <= ymax, f"{q} lies outside the window"


def signed_area(vertices):
    """Shoelace area: positive for counter-clockwise vertices; zero-area bridges add nothing."""
    v = np.asarray(vertices, dtype=float).reshape(-1, 2)
    if len(v) < 3:
        return 0.0
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def region(vertices):
    """The region a (possibly bridged) vertex ring encloses, as valid Shapely geometry."""
    v = np.asarray(vertices, dtype=float).reshape(-1, 2)
    if len(v) < 3:
        return Polygon()
    repaired = shapely.make_valid(Polygon(v))
    parts = getattr(repaired, "geoms", [repaired])
    return shapely.union_all([p for p in parts if p.geom_type in ("Polygon", "MultiPolygon")])


def check_clip_polygon(clip_polygon, vertices, window, atol=1e-9):
    """The result is Shapely's intersection as a region, in the input's orientation."""
    vertices = np.asarray(vertices, dtype=float)
    expected = Polygon(vertices).intersection(box(*window))
    returned = call(clip_polygon, vertices, window)
    assert isinstance(returned, list), f"clip_polygon returned {type(returned).__name__}, not a list"
    for v in returned:
        assert isinstance(v, np.ndarray) and v.shape == (2,), f"vertex {v!r} is not a (2,) array"
        xmin, ymin, xmax, ymax = window
        assert xmin <= v[0] <= xmax and ymin <= v[1] <= ymax, f"vertex {v} lies outside the window"
    area = signed_area(returned)
    assert abs(abs(area) - expected.area) <= atol, f"area {abs(area)}, expected {expected.area}"
    if expected.area > atol:
        assert np.sign(area) == np.sign(signed_area(vertices)), "orientation differs from the input's"
    difference = region(returned).symmetric_difference(expected).area
    assert difference <= atol, f"the region differs from the expected one by an area of {difference}"


# --- rotations ------------------------------------------------------------------------------


def scipy_matrix(angles, order):
    """The extrinsic Euler matrix, by SciPy (lower-case order = extrinsic)."""
    return Rotation.from_euler(order, angles).as_matrix()


def exact_quarter_turn(axis, sign):
    """The quarter turn by ``sign`` · π/2 about axis 0, 1 or 2, with exact integer entries."""
    return np.rint(Rotation.from_rotvec(sign * math.pi / 2 * np.eye(3)[axis]).as_matrix())


def locked_matrix(a, c, order, sign=1):
    """A gimbal-locked matrix with exact zeros: ``R_k(c) @ Q_j(±π/2) @ R_i(a)``."""
    i, j, k = ("xyz".index(axis) for axis in order)
    outer_k = Rotation.from_rotvec(c * np.eye(3)[k]).as_matrix()
    outer_i = Rotation.from_rotvec(a * np.eye(3)[i]).as_matrix()
    return outer_k @ exact_quarter_turn(j, sign) @ outer_i


def check_euler_to_matrix(euler_to_matrix, angles, order):
    assert_close(call(euler_to_matrix, angles, order), scipy_matrix(angles, order), TIGHT, "matrix")


def check_matrix_to_euler(matrix_to_euler, R, order, atol=1e-9):
    """Angles finite, in the contract's ranges, and rebuilding R (matrices compared, not angles)."""
    angles = call(matrix_to_euler, R, order)
    angles = np.asarray(angles, dtype=float)
    assert angles.shape == (3,), f"angles of shape {angles.shape}"
    assert np.all(np.isfinite(angles)), f"angles not finite: {angles}"
    a, b, c = angles
    assert -math.pi / 2 <= b <= math.pi / 2, f"middle angle {b} outside [-π/2, π/2]"
    assert -math.pi <= a <= math.pi and -math.pi <= c <= math.pi, f"outer angles {a}, {c} outside [-π, π]"
    assert_close(scipy_matrix(angles, order), R, atol, f"matrix of the angles {angles}")


def check_is_gimbal_lock(is_gimbal_lock, angles, order, expected):
    locked = call(is_gimbal_lock, angles, order)
    assert type(locked) is bool, f"is_gimbal_lock returned {type(locked).__name__}, not bool"
    assert locked is expected, f"is_gimbal_lock{tuple(angles)} = {locked}, expected {expected}"


def check_look_at(look_at, eye, target, up, atol=1e-9):
    """The eye goes to the origin, the target onto -z, up into the upper y-z half-plane."""
    view = np.asarray(call(look_at, eye, target, up), dtype=float)
    assert view.shape == (4, 4), f"view matrix of shape {view.shape}"
    assert np.all(np.isfinite(view)), f"view matrix not finite: {view}"
    eye, target, up = (np.asarray(x, dtype=float) for x in (eye, target, up))
    distance = np.linalg.norm(target - eye)
    assert_close(view[3], [0, 0, 0, 1], atol, "bottom row")
    rotation = view[:3, :3]
    assert_close(rotation @ rotation.T, np.eye(3), atol, "R R^T")
    assert abs(np.linalg.det(rotation) - 1) <= atol, f"det {np.linalg.det(rotation)}"
    assert_close(view @ np.append(eye, 1), [0, 0, 0, 1], atol * max(1, distance), "eye in camera space")
    assert_close(view @ np.append(target, 1), [0, 0, -distance, 1], atol * max(1, distance), "target in camera space")
    up_camera = rotation @ up
    assert abs(up_camera[0]) <= atol * np.linalg.norm(up) and up_camera[1] > 0, f"up maps to {up_camera}"


def orbit_oracle(eye, target, yaw, pitch, up):
    """Yaw about up, then pitch about the yawed camera's right axis, by SciPy."""
    eye, target, up = (np.asarray(x, dtype=float) for x in (eye, target, up))
    up = up / np.linalg.norm(up)
    offset = Rotation.from_rotvec(yaw * up).apply(eye - target)
    right = np.cross(-offset, up)
    right /= np.linalg.norm(right)
    return target + Rotation.from_rotvec(pitch * right).apply(offset)


def check_orbit_eye(orbit_eye, eye, target, yaw, pitch, up, atol=1e-9):
    new_eye = np.asarray(call(orbit_eye, eye, target, yaw, pitch, up), dtype=float)
    assert_close(new_eye, orbit_oracle(eye, target, yaw, pitch, up), atol, "new eye")


def check_orthonormalize(orthonormalize, M, atol=1e-9):
    """Orthonormal, det +1, first column along M's, second in the span of M's first two."""
    M = np.asarray(M, dtype=float)
    R = np.asarray(call(orthonormalize, M), dtype=float)
    assert R.shape == (3, 3), f"shape {R.shape}"
    assert_close(R.T @ R, np.eye(3), atol, "R^T R")
    assert abs(np.linalg.det(R) - 1) <= atol, f"det {np.linalg.det(R)}"
    assert_close(R[:, 0], M[:, 0] / np.linalg.norm(M[:, 0]), atol, "first column's direction")
    normal = np.cross(M[:, 0], M[:, 1])
    assert abs(np.dot(R[:, 1], normal / np.linalg.norm(normal))) <= atol, "second column leaves span(m0, m1)"
    assert np.dot(R[:, 1], M[:, 1]) > 0, "second column turned away from m1"


def check_matrix_to_quat(matrix_to_quat, R, atol=TIGHT):
    q = call(matrix_to_quat, R)
    assert_unit_quaternion(q)
    assert_same_rotation(q, Rotation.from_matrix(R).as_quat(), atol)


def check_quat_to_axis_angle(quat_to_axis_angle, q, axis, angle, rtol=1e-9):
    """Angle in [0, π] to a relative ``rtol``; a unit axis, the given one unless the angle is 0."""
    returned = call(quat_to_axis_angle, q)
    assert isinstance(returned, tuple) and len(returned) == 2, f"not (axis, angle): {returned!r}"
    got_axis, got_angle = returned
    assert type(got_angle) is float, f"angle is {type(got_angle).__name__}, not float"
    got_axis = np.asarray(got_axis, dtype=float)
    assert got_axis.shape == (3,) and np.all(np.isfinite(got_axis)), f"axis {got_axis}"
    assert abs(np.linalg.norm(got_axis) - 1) <= TIGHT, f"axis of length {np.linalg.norm(got_axis)}"
    assert 0 <= got_angle <= math.pi, f"angle {got_angle} outside [0, π]"
    assert abs(got_angle - angle) <= rtol * max(angle, 1e-300), f"angle {got_angle!r}, expected {angle!r}"
    if angle > 0:
        assert_close(got_axis, np.asarray(axis, float) / np.linalg.norm(axis), 1e-9, "axis")


def check_rotation_between(rotation_between, u, v, atol=1e-9):
    """A unit quaternion turning û onto v̂ about an axis perpendicular to both (the shortest arc)."""
    q = call(rotation_between, u, v)
    assert_unit_quaternion(q)
    u_hat, v_hat = (np.asarray(x, float) / np.linalg.norm(x) for x in (u, v))
    assert_close(Rotation.from_quat(q).apply(u_hat), v_hat, atol, "û turned")
    axis = np.asarray(q[:3], float)
    assert abs(np.dot(axis, u_hat)) <= atol, f"axis {axis} is not perpendicular to u"
    angle = 2 * math.atan2(np.linalg.norm(axis), abs(q[3]))
    arc = math.atan2(np.linalg.norm(np.cross(u_hat, v_hat)), np.dot(u_hat, v_hat))
    assert abs(angle - arc) <= 1e-6, f"a turn by {angle}, but the arc is {arc}"


def check_arcball_point(arcball_point, x, y, width, height, atol=TIGHT):
    """Unit, with the mouse's y flipped; on the sphere inside the ball, on the rim outside it."""
    p = np.asarray(call(arcball_point, x, y, width, height), dtype=float)
    assert p.shape == (3,) and np.all(np.isfinite(p)), f"point {p}"
    assert abs(np.linalg.norm(p) - 1) <= atol, f"point of length {np.linalg.norm(p)}"
    m = min(width, height)
    screen = np.array([(2 * x - width) / m, (height - 2 * y) / m])
    if screen @ screen <= 1:
        assert_close(p[:2], screen, atol, "x and y on the ball")
        assert p[2] >= 0, f"z = {p[2]} faces away from the viewer"
    else:
        assert abs(p[2]) <= atol, f"outside the ball z must be 0, got {p[2]}"
        assert_close(p[:2], screen / np.linalg.norm(screen), atol, "rim point")


def check_arcball_quat_turns_twice_the_arc(arcball_quat, p0, p1, atol=1e-9):
    p0, p1 = (np.asarray(p, float) / np.linalg.norm(p) for p in (p0, p1))
    q = call(arcball_quat, p0, p1)
    assert_unit_quaternion(q, 1e-9)
    arc = math.atan2(np.linalg.norm(np.cross(p0, p1)), np.dot(p0, p1))
    rotvec = Rotation.from_quat(q).as_rotvec()  # angle in [0, π]
    turn = np.linalg.norm(rotvec)
    twice = 2 * arc if 2 * arc <= math.pi else 2 * math.pi - 2 * arc
    assert abs(turn - twice) <= atol, f"a turn by {turn}, but twice the arc is {2 * arc}"
    if 1e-6 < 2 * arc < math.pi - 1e-6:
        axis = np.cross(p0, p1) / np.linalg.norm(np.cross(p0, p1))
        assert_close(rotvec / turn, axis, 1e-6, "turn axis (p0 × p1)")


def slerp_oracle(q0, q1, t):
    """q0 (q0* q1)^t along the shorter way, by SciPy's rotation vectors (any real t)."""
    r0, r1 = Rotation.from_quat(q0), Rotation.from_quat(q1)
    step = (r0.inv() * r1).as_rotvec()  # angle in [0, π]: the shorter way
    return (r0 * Rotation.from_rotvec(np.multiply.outer(np.atleast_1d(t), step))).as_quat()


def check_slerp(slerp, q0, q1, t, atol=1e-9):
    """Shape (4,) or (n, 4); unit rows; the rotations of SciPy's slerp; starting at +q0."""
    returned = np.asarray(call(slerp, q0, q1, t), dtype=float)
    expected_shape = (4,) if np.ndim(t) == 0 else (len(t), 4)
    assert returned.shape == expected_shape, f"shape {returned.shape}, expected {expected_shape}"
    rows = returned.reshape(-1, 4)
    assert np.all(np.isfinite(rows)), f"not finite: {rows}"
    assert_close(np.linalg.norm(rows, axis=1), np.ones(len(rows)), 1e-12, "norms")
    q0_hat = np.asarray(q0, float) / np.linalg.norm(q0)
    for row, expected in zip(rows, slerp_oracle(q0, q1, t)):
        assert_same_rotation(row, expected, atol)
    # The path starts at +q0 and stays on its side while t is in [0, 1] (shorter way).
    inside = (np.atleast_1d(t) >= 0) & (np.atleast_1d(t) <= 1)
    assert np.all(rows[inside] @ q0_hat >= -atol), "the path leaves q0's hemisphere"


# --- properties -----------------------------------------------------------------------------


def check_rotation_matrix(R, atol=1e-12):
    """Orthonormal with determinant +1."""
    R = np.asarray(R, dtype=float)
    assert R.shape == (3, 3), f"shape {R.shape}"
    assert_close(R.T @ R, np.eye(3), atol, "R^T R")
    assert abs(np.linalg.det(R) - 1) <= atol, f"det {np.linalg.det(R)}"


def check_q_and_minus_q_give_one_matrix(quat_to_matrix, q, atol=1e-14):
    q = np.asarray(q, dtype=float)
    assert_close(call(quat_to_matrix, -q), call(quat_to_matrix, q), atol, "matrix of -q")


def check_product_composes_matrices(quat_multiply, quat_to_matrix, q1, q2, atol=1e-12):
    """``quat_to_matrix(q1 q2) == quat_to_matrix(q1) @ quat_to_matrix(q2)``."""
    product = call(quat_multiply, q1, q2)
    expected = call(quat_to_matrix, q1) @ call(quat_to_matrix, q2)
    assert_close(call(quat_to_matrix, product), expected, atol, "matrix of q1 q2")


def rotation_angle(qa, qb):
    """The angle of the turn from orientation qa to qb, in [0, π]."""
    return float((Rotation.from_quat(qa).inv() * Rotation.from_quat(qb)).magnitude())


def check_constant_angular_speed(slerp, q0, q1, steps=8, atol=1e-7):
    """Equal values of t apart give equal turns, all along the shorter way from q0 to q1."""
    t = np.linspace(0, 1, steps + 1)
    path = np.asarray(call(slerp, q0, q1, t), dtype=float)
    assert path.shape == (steps + 1, 4), f"shape {path.shape}"
    turns = [rotation_angle(a, b) for a, b in zip(path[:-1], path[1:])]
    total = rotation_angle(q0, q1)
    assert_close(turns, np.full(steps, total / steps), atol, "turn per step")


def check_shortest_path(slerp, q0, q1, atol=1e-7):
    """Halfway, the turn from q0 is half the smaller of the two turns joining q0 and q1."""
    halfway = call(slerp, q0, q1, 0.5)
    assert_unit_quaternion(halfway, 1e-12)
    travelled = rotation_angle(q0, halfway)
    assert abs(travelled - rotation_angle(q0, q1) / 2) <= atol, (
        f"turned {travelled} by t = 0.5, half the shorter way is {rotation_angle(q0, q1) / 2}"
    )


def check_orbit_keeps_the_distance(orbit_eye, eye, target, yaw, pitch, up, rtol=1e-9):
    new_eye = np.asarray(call(orbit_eye, eye, target, yaw, pitch, up), dtype=float)
    before = np.linalg.norm(np.subtract(eye, target))
    after = np.linalg.norm(new_eye - target)
    assert abs(after - before) <= rtol * before, f"distance {after}, was {before}"
