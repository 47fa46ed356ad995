# base: vectorised
# expect: quat_from_axis_angle scalar-first
"""The scalar put first: [cos(θ/2), sin(θ/2) n]."""


def quat_from_axis_angle(axis, angle):
    n = _unit(axis, "axis", 3)
    return np.append(np.cos(angle / 2), np.sin(angle / 2) * n)
