# base: vectorised
# expect: outcode top-bottom-swapped
"""Screen habits: y taken as growing downwards, so TOP is flagged below ymin."""


def outcode(point, window):
    p = _array(point, "point", (2,))
    w = _window(window)
    flags = np.array([p[0] < w[0], p[0] > w[2], p[1] > w[3], p[1] < w[1]])
    return int(np.dot(flags, [LEFT, RIGHT, BOTTOM, TOP]))
