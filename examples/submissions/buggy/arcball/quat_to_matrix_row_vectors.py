# base: vectorised
# expect: quat_to_matrix inverse-rotation
# expect: quat_rotate inverse-rotation
"""The slide's matrix copied as printed: it is for row vectors, the transpose of ours."""


def quat_to_matrix(q):
    x, y, z, w = _unit(q, "q", 4)
    return np.array([
        [1 - 2 * y * y - 2 * z * z, 2 * x * y + 2 * w * z, 2 * x * z - 2 * w * y],
        [2 * x * y - 2 * w * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z + 2 * w * x],
        [2 * x * z + 2 * w * y, 2 * y * z - 2 * w * x, 1 - 2 * x * x - 2 * y * y],
    ])
