# base: vectorised
# expect: outcode boundary-outside
"""Non-strict comparisons: a point on the edge is flagged as beyond it."""


def outcode(point, window):
    p = _array(point, "point", (2,))
    w = _window(window)
    flags = np.array([p[0] <= w[0], p[0] >= w[2], p[1] <= w[1], p[1] >= w[3]])
    return int(np.dot(flags, [LEFT, RIGHT, BOTTOM, TOP]))
