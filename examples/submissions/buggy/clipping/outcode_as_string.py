# base: vectorised
# expect: outcode none
"""The outcode returned as the slide writes it, a string of four bits."""


def outcode(point, window):
    p = _array(point, "point", (2,))
    w = _window(window)
    flags = [p[1] > w[3], p[1] < w[1], p[0] > w[2], p[0] < w[0]]
    return "".join("1" if f else "0" for f in flags)
