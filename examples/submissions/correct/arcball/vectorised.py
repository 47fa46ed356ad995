"""Quaternions and the arcball with NumPy: products as 4×4 matrices, rotations as matrices."""

import numpy as np


def _array(value, name, shape):
    array = np.asarray(value, dtype=float)
    if array.shape != shape or not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite with shape {shape}")
    return array


def _unit(value, name, size):
    v = _array(value, name, (size,))
    n = np.linalg.norm(v)
    if n == 0:
        raise ValueError(f"{name} must not be the zero vector")
    return v / n


def _left(q):
    """The matrix L(q) with L(q) @ p == q p (Hamilton, scalar last)."""
    x, y, z, w = q
    return np.array([[w, -z, y, x], [z, w, -x, y], [-y, x, w, z], [-x, -y, -z, w]])


def quat_multiply(q1, q2):
    return _left(_array(q1, "q1", (4,))) @ _array(q2, "q2", (4,))


def quat_conjugate(q):
    return _array(q, "q", (4,)) * np.array([-1.0, -1.0, -1.0, 1.0])


def quat_from_axis_angle(axis, angle):
    n = _unit(axis, "axis", 3)
    return np.append(np.sin(angle / 2) * n, np.cos(angle / 2))


def quat_to_axis_angle(q):
    q = _unit(q, "q", 4)
    q = q if q[3] >= 0 else -q
    s = np.linalg.norm(q[:3])
    if s == 0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    return q[:3] / s, float(2 * np.arctan2(s, q[3]))


def quat_to_matrix(q):
    x, y, z, w = _unit(q, "q", 4)
    v = np.array([x, y, z])
    skew = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return (w * w - v @ v) * np.eye(3) + 2 * np.outer(v, v) + 2 * w * skew


def matrix_to_quat(R):
    R = _array(R, "R", (3, 3))
    # The symmetric 4x4 matrix whose top eigenvector is the quaternion (Bar-Itzhack).
    K = np.array([
        [R[0, 0] - R[1, 1] - R[2, 2], R[1, 0] + R[0, 1], R[2, 0] + R[0, 2], R[2, 1] - R[1, 2]],
        [R[1, 0] + R[0, 1], R[1, 1] - R[0, 0] - R[2, 2], R[2, 1] + R[1, 2], R[0, 2] - R[2, 0]],
        [R[2, 0] + R[0, 2], R[2, 1] + R[1, 2], R[2, 2] - R[0, 0] - R[1, 1], R[1, 0] - R[0, 1]],
        [R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1], R[0, 0] + R[1, 1] + R[2, 2]],
    ]) / 3.0
    values, vectors = np.linalg.eigh(K)
    return vectors[:, np.argmax(values)]


def quat_rotate(q, v):
    return quat_to_matrix(q) @ _array(v, "v", (3,))


def rotate_axis_angle(v, axis, angle):
    v = _array(v, "v", (3,))
    n = _unit(axis, "axis", 3)
    return v * np.cos(angle) + n * (n @ v) * (1 - np.cos(angle)) + np.cross(n, v) * np.sin(angle)


def rotation_between(u, v):
    u, v = _unit(u, "u", 3), _unit(v, "v", 3)
    half = u + v
    if np.linalg.norm(half) < 1e-8:
        # Opposite: a half turn about any axis perpendicular to u.
        other = np.eye(3)[np.argmin(np.abs(u))]
        axis = np.cross(u, other)
        return np.append(axis / np.linalg.norm(axis), 0.0)
    half /= np.linalg.norm(half)
    # The quaternion [u × h, u · h] turns u onto v: twice the arc from u to the half-way h.
    q = np.append(np.cross(u, half), u @ half)
    return q / np.linalg.norm(q)


def arcball_point(x, y, width, height):
    if width <= 0 or height <= 0:
        raise ValueError("width and height must be positive")
    m = min(width, height)
    p = np.array([(2.0 * x - width) / m, (height - 2.0 * y) / m, 0.0])
    r2 = p[:2] @ p[:2]
    if r2 <= 1:
        p[2] = np.sqrt(1 - r2)
        return p
    return p / np.sqrt(r2)


def arcball_quat(p0, p1):
    p0, p1 = _array(p0, "p0", (3,)), _array(p1, "p1", (3,))
    return np.append(np.cross(p0, p1), p0 @ p1)


def arcball_update(q_down, start, current, width, height):
    drag = arcball_quat(arcball_point(*start, width, height),
                        arcball_point(*current, width, height))
    return quat_multiply(drag, _unit(q_down, "q_down", 4))
