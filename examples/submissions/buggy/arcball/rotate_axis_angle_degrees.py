# base: vectorised
# expect: rotate_axis_angle degrees
"""The angle converted from degrees before the formula."""

_radians = rotate_axis_angle


def rotate_axis_angle(v, axis, angle):
    return _radians(v, axis, np.radians(angle))
