# base: vectorised
# expect: clip_polygon none
"""Clipped against the left and right edges only; the top and bottom were forgotten."""


def clip_polygon(vertices, window):
    polygon = np.asarray(vertices, dtype=float)
    if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
        raise ValueError("vertices must have shape (n, 2), n >= 3")
    w = _window(window)
    for axis, bound, keep_below in ((0, w[0], False), (0, w[2], True)):
        polygon = _clip_edge(polygon, axis, bound, keep_below)
    return polygon if len(polygon) else []
