# base: vectorised
# expect: rotation_x degrees
"""The angle converted from degrees, as if the caller passed 90 for a quarter turn."""


def rotation_x(theta):
    return _axis(0, np.radians(float(theta)))
