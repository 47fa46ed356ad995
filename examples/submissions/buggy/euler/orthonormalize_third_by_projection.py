# base: vectorised
# expect: orthonormalize none
"""The third column by Gram–Schmidt too, so a left-handed input stays left-handed."""


def orthonormalize(R):
    R = _array(R, "R", (3, 3))
    x = _normalize(R[:, 0], "column 0")
    y = _normalize(R[:, 1] - (R[:, 1] @ x) * x, "column 1")
    z = _normalize(R[:, 2] - (R[:, 2] @ x) * x - (R[:, 2] @ y) * y, "column 2")
    return np.column_stack([x, y, z])
