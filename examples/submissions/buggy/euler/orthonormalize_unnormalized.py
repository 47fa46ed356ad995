# base: vectorised
# expect: orthonormalize not-normalized
"""Gram–Schmidt that makes the columns perpendicular but forgets to make them unit."""


def orthonormalize(R):
    R = _array(R, "R", (3, 3))
    x = R[:, 0]
    y = R[:, 1] - (R[:, 1] @ x) / (x @ x) * x
    return np.column_stack([x, y, np.cross(x, y)])
