# base: scalar
# expect: quat_from_axis_angle degrees
"""The angle converted from degrees first."""

_from_radians = quat_from_axis_angle


def quat_from_axis_angle(axis, angle):
    return _from_radians(axis, math.radians(angle))
