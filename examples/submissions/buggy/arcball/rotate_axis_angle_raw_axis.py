# base: vectorised
# expect: rotate_axis_angle not-normalized
"""Rodrigues' formula with the axis as given: right only for unit axes."""


def rotate_axis_angle(v, axis, angle):
    v = _array(v, "v", (3,))
    n = _array(axis, "axis", (3,))
    if not n.any():
        raise ValueError("axis must not be the zero vector")
    return v * np.cos(angle) + n * (n @ v) * (1 - np.cos(angle)) + np.cross(n, v) * np.sin(angle)
