"""Quaternions and the arcball with the math module and tuples; arrays only on the way out."""

import math

import numpy as np


def _numbers(value, name, count):
    try:
        items = [float(v) for v in value]
    except TypeError:
        raise ValueError(f"{name} must be {count} numbers") from None
    if len(items) != count or not all(math.isfinite(v) for v in items):
        raise ValueError(f"{name} must be {count} finite numbers")
    return items


def _unit(v, name):
    length = math.sqrt(sum(c * c for c in v))
    if length == 0.0:
        raise ValueError(f"{name} must not be the zero vector")
    return [c / length for c in v]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _mul(p, q):
    (x1, y1, z1, w1), (x2, y2, z2, w2) = p, q
    return [
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
    ]


def quat_multiply(q1, q2):
    return np.array(_mul(_numbers(q1, "q1", 4), _numbers(q2, "q2", 4)))


def quat_conjugate(q):
    x, y, z, w = _numbers(q, "q", 4)
    return np.array([-x, -y, -z, w])


def quat_from_axis_angle(axis, angle):
    n = _unit(_numbers(axis, "axis", 3), "axis")
    half = float(angle) / 2
    return np.array([math.sin(half) * c for c in n] + [math.cos(half)])


def quat_to_axis_angle(q):
    x, y, z, w = _unit(_numbers(q, "q", 4), "q")
    if w < 0:
        x, y, z, w = -x, -y, -z, -w
    s = math.sqrt(x * x + y * y + z * z)
    if s == 0.0:
        return np.array([0.0, 0.0, 1.0]), 0.0
    return np.array([x / s, y / s, z / s]), 2 * math.atan2(s, w)


def quat_to_matrix(q):
    x, y, z, w = _unit(_numbers(q, "q", 4), "q")
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_quat(R):
    try:
        m = [list(map(float, row)) for row in R]
    except TypeError:
        raise ValueError("R must be a 3x3 matrix") from None
    if len(m) != 3 or any(len(row) != 3 for row in m):
        raise ValueError("R must be a 3x3 matrix")
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]
    elif m[0][0] >= m[1][1] and m[0][0] >= m[2][2]:
        s = 2 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = [s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] >= m[2][2]:
        s = 2 * math.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = 2 * math.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s]
    return np.array(_unit(q, "q"))


def quat_rotate(q, v):
    q = _unit(_numbers(q, "q", 4), "q")
    v = _numbers(v, "v", 3)
    conj = [-q[0], -q[1], -q[2], q[3]]
    return np.array(_mul(_mul(q, v + [0.0]), conj)[:3])


def rotate_axis_angle(v, axis, angle):
    v = _numbers(v, "v", 3)
    n = _unit(_numbers(axis, "axis", 3), "axis")
    c, s = math.cos(float(angle)), math.sin(float(angle))
    nv, nxv = _dot(n, v), _cross(n, v)
    return np.array([v[i] * c + n[i] * nv * (1 - c) + nxv[i] * s for i in range(3)])


def rotation_between(u, v):
    u = _unit(_numbers(u, "u", 3), "u")
    v = _unit(_numbers(v, "v", 3), "v")
    axis = _cross(u, v)
    sin_angle = math.sqrt(_dot(axis, axis))
    angle = math.atan2(sin_angle, _dot(u, v))
    if sin_angle < 1e-300:
        if _dot(u, v) > 0:
            return np.array([0.0, 0.0, 0.0, 1.0])
        helper = [1.0, 0.0, 0.0] if abs(u[0]) < 0.9 else [0.0, 1.0, 0.0]
        axis = _cross(u, helper)
    axis = [a - _dot(axis, u) * b for a, b in zip(axis, u)]
    n = _unit(axis, "axis")
    return np.array([math.sin(angle / 2) * c for c in n] + [math.cos(angle / 2)])


def arcball_point(x, y, width, height):
    x, y, width, height = float(x), float(y), float(width), float(height)
    if width <= 0 or height <= 0:
        raise ValueError("width and height must be positive")
    m = min(width, height)
    sx, sy = (2 * x - width) / m, (height - 2 * y) / m
    r2 = sx * sx + sy * sy
    if r2 <= 1:
        return np.array([sx, sy, math.sqrt(1 - r2)])
    r = math.sqrt(r2)
    return np.array([sx / r, sy / r, 0.0])


def arcball_quat(p0, p1):
    p0 = _numbers(p0, "p0", 3)
    p1 = _numbers(p1, "p1", 3)
    return np.array(_cross(p0, p1) + [_dot(p0, p1)])


def arcball_update(q_down, start, current, width, height):
    p0 = arcball_point(*_numbers(start, "start", 2), width, height)
    p1 = arcball_point(*_numbers(current, "current", 2), width, height)
    return quat_multiply(arcball_quat(p0, p1), _unit(_numbers(q_down, "q_down", 4), "q_down"))
