# base: vectorised
# expect: quat_multiply scalar-first
# expect: arcball_update none
"""The product written for [w, x, y, z], the layout of many textbooks."""


def quat_multiply(q1, q2):
    w1, x1, y1, z1 = _array(q1, "q1", (4,))
    w2, x2, y2, z2 = _array(q2, "q2", (4,))
    return np.array([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])
