# base: vectorised
# expect: matrix_to_euler gimbal-unhandled
"""The textbook decomposition: the middle angle by asin, the others by atan2, no lock case."""


def matrix_to_euler(R, order="xyz"):
    R = _array(R, "R", (3, 3))
    if order not in ORDERS:
        raise ValueError("order must be a Tait-Bryan order")
    perm = ["xyz".index(a) for a in order]
    P = np.eye(3)[perm]
    M = P @ R @ P.T
    b = np.arcsin(-M[2, 0])
    a = np.arctan2(M[2, 1], M[2, 2])
    c = np.arctan2(M[1, 0], M[0, 0])
    return np.array([a, b, c]) * np.linalg.det(P)
