# base: vectorised
# expect: arcball_quat single-arc
# expect: arcball_update single-arc
"""The drag turned into a turn by the arc itself: the quaternion of angle φ, not 2φ."""


def arcball_quat(p0, p1):
    p0, p1 = _array(p0, "p0", (3,)), _array(p1, "p1", (3,))
    axis = np.cross(p0, p1)
    length = np.linalg.norm(axis)
    if length == 0:
        return np.array([0.0, 0.0, 0.0, 1.0])
    arc = np.arctan2(length, p0 @ p1)
    return np.append(np.sin(arc / 2) * axis / length, np.cos(arc / 2))
