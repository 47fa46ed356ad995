"""Clipping with NumPy: outcodes by array tests, Liang–Barsky for lines, array-based S–H."""

import numpy as np

LEFT, RIGHT, BOTTOM, TOP = 1, 2, 4, 8


def _array(value, name, shape):
    array = np.asarray(value, dtype=float)
    if array.shape != shape or not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite with shape {shape}")
    return array


def _window(window):
    w = _array(window, "window", (4,))
    if not (w[0] < w[2] and w[1] < w[3]):
        raise ValueError("window must have xmin < xmax and ymin < ymax")
    return w


def outcode(point, window):
    p = _array(point, "point", (2,))
    w = _window(window)
    flags = np.array([p[0] < w[0], p[0] > w[2], p[1] < w[1], p[1] > w[3]])
    return int(np.dot(flags, [LEFT, RIGHT, BOTTOM, TOP]))


def clip_line(p0, p1, window):
    """Liang–Barsky: the parameter interval of the segment inside all four half-planes."""
    a = _array(p0, "p0", (2,))
    b = _array(p1, "p1", (2,))
    w = _window(window)
    d = b - a
    p = np.array([-d[0], d[0], -d[1], d[1]])
    q = np.array([a[0] - w[0], w[2] - a[0], a[1] - w[1], w[3] - a[1]])
    if np.any((p == 0) & (q < 0)):
        return None
    t0, t1 = 0.0, 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        r = q / p
    entering = p < 0
    leaving = p > 0
    if entering.any():
        t0 = max(t0, float(r[entering].max()))
    if leaving.any():
        t1 = min(t1, float(r[leaving].min()))
    if t0 > t1:
        return None
    start = a + t0 * d if t0 > 0 else a.copy()
    end = a + t1 * d if t1 < 1 else b.copy()
    lower, upper = w[:2], w[2:]
    return np.clip(start, lower, upper), np.clip(end, lower, upper)


def _clip_edge(points, axis, bound, keep_below):
    if len(points) == 0:
        return points
    s = np.roll(points, 1, axis=0)
    inside_p = points[:, axis] <= bound if keep_below else points[:, axis] >= bound
    inside_s = np.roll(inside_p, 1)
    output = []
    for i in range(len(points)):
        if inside_p[i] != inside_s[i]:
            inner, outer = (points[i], s[i]) if inside_p[i] else (s[i], points[i])
            t = (bound - inner[axis]) / (outer[axis] - inner[axis])
            crossing = inner + t * (outer - inner)
            crossing[axis] = bound
            other = 1 - axis
            crossing[other] = np.clip(crossing[other], min(inner[other], outer[other]),
                                      max(inner[other], outer[other]))
            output.append(crossing)
        if inside_p[i]:
            output.append(points[i])
    return np.array(output).reshape(-1, 2)


def clip_polygon(vertices, window):
    polygon = np.asarray(vertices, dtype=float)
    if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
        raise ValueError("vertices must have shape (n, 2), n >= 3")
    if not np.all(np.isfinite(polygon)):
        raise ValueError("vertices must be finite")
    w = _window(window)
    for axis, bound, keep_below in ((0, w[0], False), (0, w[2], True), (1, w[1], False),
                                    (1, w[3], True)):
        polygon = _clip_edge(polygon, axis, bound, keep_below)
    return polygon if len(polygon) else []
