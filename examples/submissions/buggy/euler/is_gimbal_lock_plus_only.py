# base: vectorised
# expect: is_gimbal_lock none
"""Only +π/2 counts as locked: −π/2 and the angles equal to them modulo π are missed."""


def is_gimbal_lock(angles, order="xyz", tol=1e-6):
    angles = _array(angles, "angles", (3,))
    return bool(abs(angles[1] - np.pi / 2) <= tol)
