# base: vectorised
# expect: orbit_eye degrees
"""Yaw and pitch converted from degrees, as the viewer's sliders show them."""

_orbit = orbit_eye


def orbit_eye(eye, target, yaw, pitch, up=(0, 1, 0)):
    return _orbit(eye, target, np.radians(yaw), np.radians(pitch), up)
