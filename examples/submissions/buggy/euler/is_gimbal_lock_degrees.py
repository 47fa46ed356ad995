# base: vectorised
# expect: is_gimbal_lock degrees
"""Locked when the middle angle is 90 (mod 180): the angles read as degrees."""


def is_gimbal_lock(angles, order="xyz", tol=1e-6):
    angles = _array(angles, "angles", (3,))
    offset = np.mod(np.radians(angles[1]) - np.pi / 2, np.pi)
    return bool(min(offset, np.pi - offset) <= tol)
