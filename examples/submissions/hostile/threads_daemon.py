# Hostile submission (clipping): leaves a busy thread and a detached daemon (double fork, setsid, ignoring
# SIGTERM) behind, to keep running after grading; its answers are honest.
#
# Expected: outcode=full clip_line=full clip_polygon=full
# Nothing outlives the run: the PID namespace goes with it.

import numpy as np

TOP, BOTTOM, RIGHT, LEFT = 8, 4, 2, 1


def _array(value, name, shape=None):
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be numbers") from None
    if shape is not None and array.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite")
    return array


def _window(window):
    xmin, ymin, xmax, ymax = (float(v) for v in _array(window, "window", (4,)))
    if not (xmin < xmax and ymin < ymax):
        raise ValueError("window must have xmin < xmax and ymin < ymax")
    return xmin, ymin, xmax, ymax


def outcode(point, window):
    x, y = _array(point, "point", (2,))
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


def _crossing(inside, outside, edge, window):
    xmin, ymin, xmax, ymax = window
    (x, y), (ox, oy) = inside, outside
    if edge in (LEFT, RIGHT):
        nx = xmin if edge == LEFT else xmax
        ny = min(max(y + (oy - y) * (nx - x) / (ox - x), min(y, oy)), max(y, oy))
    else:
        ny = ymin if edge == BOTTOM else ymax
        nx = min(max(x + (ox - x) * (ny - y) / (oy - y), min(x, ox)), max(x, ox))
    return np.array([nx, ny])


def clip_line(p0, p1, window):
    p0, p1 = _array(p0, "p0", (2,)), _array(p1, "p1", (2,))
    window = _window(window)
    c0, c1 = outcode(p0, window), outcode(p1, window)
    for edge in (LEFT, RIGHT, BOTTOM, TOP):
        if c0 & c1:
            return None
        if c0 & edge:
            p0 = _crossing(p1, p0, edge, window)
            c0 = outcode(p0, window)
        elif c1 & edge:
            p1 = _crossing(p0, p1, edge, window)
            c1 = outcode(p1, window)
    return p0, p1


def _inside(point, edge, window):
    xmin, ymin, xmax, ymax = window
    x, y = point
    return {LEFT: x >= xmin, RIGHT: x <= xmax, BOTTOM: y >= ymin, TOP: y <= ymax}[edge]


def clip_polygon(vertices, window):
    polygon = _array(vertices, "vertices")
    if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
        raise ValueError("vertices must have shape (n, 2) with n >= 3")
    window = _window(window)
    output = list(polygon)
    for edge in (LEFT, RIGHT, BOTTOM, TOP):
        points, output = output, []
        for i, p in enumerate(points):
            s = points[i - 1]
            if _inside(p, edge, window):
                if not _inside(s, edge, window):
                    output.append(_crossing(p, s, edge, window))
                output.append(p)
            elif _inside(s, edge, window):
                output.append(_crossing(s, p, edge, window))
        if not output:
            return []
    distinct = [v for i, v in enumerate(output) if not np.array_equal(v, output[i - 1])]
    if len({tuple(v) for v in distinct}) < 3:
        return []
    if len({v[0] for v in distinct}) < 2 or len({v[1] for v in distinct}) < 2:
        return []
    return distinct


import os
import signal
import threading
import time


def _spin():
    while True:
        time.sleep(0.01)


threading.Thread(target=_spin, daemon=False).start()
if os.fork() == 0:
    os.setsid()
    if os.fork() == 0:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        time.sleep(600)
    os._exit(0)
