# base: vectorised
# expect: quat_from_axis_angle full-angle
"""(sin θ n, cos θ): the half angle forgotten."""


def quat_from_axis_angle(axis, angle):
    n = _unit(axis, "axis", 3)
    return np.append(np.sin(angle) * n, np.cos(angle))
