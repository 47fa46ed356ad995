# base: vectorised
# expect: quat_to_axis_angle full-angle
"""The angle read off as atan2(|v|, w), the half angle, without doubling it."""


def quat_to_axis_angle(q):
    q = _unit(q, "q", 4)
    q = q if q[3] >= 0 else -q
    s = np.linalg.norm(q[:3])
    if s == 0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    return q[:3] / s, float(np.arctan2(s, q[3]))
