"""Clipping written with plain floats and loops: Cohen–Sutherland and Sutherland–Hodgman."""

import math

LEFT, RIGHT, BOTTOM, TOP = 1, 2, 4, 8


def _pair(value, name):
    try:
        items = [float(v) for v in value]
    except TypeError:
        raise ValueError(f"{name} must be a sequence of numbers") from None
    if len(items) != 2 or not all(math.isfinite(v) for v in items):
        raise ValueError(f"{name} must be two finite numbers")
    return items[0], items[1]


def _window(window):
    try:
        bounds = [float(v) for v in window]
    except TypeError:
        raise ValueError("window must be four numbers") from None
    if len(bounds) != 4 or not (bounds[0] < bounds[2] and bounds[1] < bounds[3]):
        raise ValueError("window must be (xmin, ymin, xmax, ymax) with xmin < xmax, ymin < ymax")
    return bounds


def outcode(point, window):
    x, y = _pair(point, "point")
    xmin, ymin, xmax, ymax = _window(window)
    code = 0
    if y > ymax:
        code |= TOP
    elif y < ymin:
        code |= BOTTOM
    if x > xmax:
        code |= RIGHT
    elif x < xmin:
        code |= LEFT
    return code


def _cut(inside, outside, edge, window):
    xmin, ymin, xmax, ymax = window
    (x0, y0), (x1, y1) = inside, outside
    if edge in (LEFT, RIGHT):
        x = xmin if edge == LEFT else xmax
        y = y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        y = min(max(y, min(y0, y1)), max(y0, y1))
    else:
        y = ymin if edge == BOTTOM else ymax
        x = x0 + (x1 - x0) * (y - y0) / (y1 - y0)
        x = min(max(x, min(x0, x1)), max(x0, x1))
    return (x, y)


def clip_line(p0, p1, window):
    a, b = _pair(p0, "p0"), _pair(p1, "p1")
    w = _window(window)
    ca, cb = outcode(a, w), outcode(b, w)
    for edge in (LEFT, RIGHT, BOTTOM, TOP):
        if ca & cb:
            return None
        if ca & edge:
            a = _cut(b, a, edge, w)
            ca = outcode(a, w)
        elif cb & edge:
            b = _cut(a, b, edge, w)
            cb = outcode(b, w)
    if ca or cb:
        return None
    import numpy as np  # the contract asks for arrays out
    return np.array(a), np.array(b)


def _inside(point, edge, window):
    xmin, ymin, xmax, ymax = window
    x, y = point
    if edge == LEFT:
        return x >= xmin
    if edge == RIGHT:
        return x <= xmax
    if edge == BOTTOM:
        return y >= ymin
    return y <= ymax


def clip_polygon(vertices, window):
    try:
        polygon = [_pair(v, "vertices") for v in vertices]
    except ValueError:
        raise ValueError("vertices must be (x, y) pairs") from None
    if len(polygon) < 3:
        raise ValueError("vertices must hold at least three points")
    w = _window(window)
    for edge in (LEFT, RIGHT, BOTTOM, TOP):
        points, polygon = polygon, []
        for index, p in enumerate(points):
            s = points[index - 1]
            if _inside(p, edge, w):
                if not _inside(s, edge, w):
                    polygon.append(_cut(p, s, edge, w))
                polygon.append(p)
            elif _inside(s, edge, w):
                polygon.append(_cut(s, p, edge, w))
        if not polygon:
            return []
    return [list(p) for p in polygon]
