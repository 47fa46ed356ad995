# base: vectorised
# expect: quat_to_axis_angle none
"""The angle as 2 acos(w): it rounds tiny angles to zero."""


def quat_to_axis_angle(q):
    q = _unit(q, "q", 4)
    q = q if q[3] >= 0 else -q
    s = np.linalg.norm(q[:3])
    if s == 0:
        return np.array([1.0, 0.0, 0.0]), 0.0
    return q[:3] / s, float(2 * np.arccos(min(1.0, q[3])))
