# base: vectorised
# expect: matrix_to_quat scalar-first
"""The quaternion handed back as [w, x, y, z]."""

_xyzw = matrix_to_quat


def matrix_to_quat(R):
    return np.roll(_xyzw(R), 1)
