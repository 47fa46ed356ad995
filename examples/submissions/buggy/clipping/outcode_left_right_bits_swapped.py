# base: vectorised
# expect: outcode outcode-bit-order
"""LEFT and RIGHT on each other's bit: the slide's 0010 read as 'left'."""


def outcode(point, window):
    p = _array(point, "point", (2,))
    w = _window(window)
    flags = np.array([p[0] < w[0], p[0] > w[2], p[1] < w[1], p[1] > w[3]])
    return int(np.dot(flags, [2, 1, 4, 8]))
