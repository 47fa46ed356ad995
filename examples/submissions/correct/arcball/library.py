"""Quaternions and the arcball with SciPy's Rotation for conversions and turning vectors."""

import numpy as np
from scipy.spatial.transform import Rotation


def _array(value, name, shape):
    array = np.asarray(value, dtype=float)
    if array.shape != shape or not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite with shape {shape}")
    return array


def _unit(value, name, size):
    v = _array(value, name, (size,))
    if not v.any():
        raise ValueError(f"{name} must not be the zero vector")
    return v / np.linalg.norm(v)


def quat_multiply(q1, q2):
    (x1, y1, z1, w1), (x2, y2, z2, w2) = _array(q1, "q1", (4,)), _array(q2, "q2", (4,))
    v1, v2 = np.array([x1, y1, z1]), np.array([x2, y2, z2])
    # The slide's product: [w1 v2 + w2 v1 + v1 × v2, w1 w2 − v1 · v2].
    return np.append(w1 * v2 + w2 * v1 + np.cross(v1, v2), w1 * w2 - v1 @ v2)


def quat_conjugate(q):
    q = _array(q, "q", (4,))
    return np.append(-q[:3], q[3])


def quat_from_axis_angle(axis, angle):
    n = _unit(axis, "axis", 3)
    return np.append(np.sin(angle / 2) * n, np.cos(angle / 2))


def quat_to_axis_angle(q):
    rotvec = Rotation.from_quat(_unit(q, "q", 4)).as_rotvec()
    angle = float(np.linalg.norm(rotvec))
    if angle == 0.0:
        return np.array([0.0, 0.0, 1.0]), 0.0
    return rotvec / angle, angle


def quat_to_matrix(q):
    return Rotation.from_quat(_unit(q, "q", 4)).as_matrix()


def matrix_to_quat(R):
    return Rotation.from_matrix(_array(R, "R", (3, 3))).as_quat()


def quat_rotate(q, v):
    return Rotation.from_quat(_unit(q, "q", 4)).apply(_array(v, "v", (3,)))


def rotate_axis_angle(v, axis, angle):
    n = _unit(axis, "axis", 3)
    return Rotation.from_rotvec(float(angle) * n).apply(_array(v, "v", (3,)))


def rotation_between(u, v):
    u, v = _unit(u, "u", 3), _unit(v, "v", 3)
    axis = np.cross(u, v)
    angle = np.arctan2(np.linalg.norm(axis), u @ v)
    axis = axis - (axis @ u) * u
    if np.linalg.norm(axis) == 0:
        if u @ v > 0:
            return np.array([0.0, 0.0, 0.0, 1.0])
        axis = np.cross(u, np.eye(3)[np.argmin(np.abs(u))])
    return Rotation.from_rotvec(angle * axis / np.linalg.norm(axis)).as_quat()


def arcball_point(x, y, width, height):
    if width <= 0 or height <= 0:
        raise ValueError("width and height must be positive")
    m = min(width, height)
    sx, sy = (2.0 * x - width) / m, (height - 2.0 * y) / m
    r2 = sx * sx + sy * sy
    if r2 <= 1:
        return np.array([sx, sy, np.sqrt(1 - r2)])
    return np.array([sx, sy, 0.0]) / np.sqrt(r2)


def arcball_quat(p0, p1):
    p0, p1 = _array(p0, "p0", (3,)), _array(p1, "p1", (3,))
    return np.append(np.cross(p0, p1), p0 @ p1)


def arcball_update(q_down, start, current, width, height):
    drag = arcball_quat(arcball_point(*start, width, height),
                        arcball_point(*current, width, height))
    return quat_multiply(drag, _unit(q_down, "q_down", 4))
