# base: vectorised
# expect: orbit_eye inverse-rotation
"""Camera motion confused with object motion: the eye turns by −yaw and −pitch."""

_orbit = orbit_eye


def orbit_eye(eye, target, yaw, pitch, up=(0, 1, 0)):
    return _orbit(eye, target, -yaw, -pitch, up)
