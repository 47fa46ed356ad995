# base: vectorised
# expect: outcode outcode-bit-order
"""The flags in the order they are named, top first: TOP = 1, BOTTOM = 2, RIGHT = 4, LEFT = 8."""


def outcode(point, window):
    p = _array(point, "point", (2,))
    w = _window(window)
    flags = np.array([p[1] > w[3], p[1] < w[1], p[0] > w[2], p[0] < w[0]])
    return int(np.dot(flags, [1, 2, 4, 8]))
