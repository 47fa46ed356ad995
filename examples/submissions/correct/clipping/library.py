"""Clipping with Shapely: the window as a box, intersections by GEOS, orientation restored."""

import numpy as np
from shapely.geometry import LineString, Point, Polygon, box
from shapely.geometry.polygon import orient

LEFT, RIGHT, BOTTOM, TOP = 1, 2, 4, 8


def _array(value, name, shape=None):
    array = np.asarray(value, dtype=float)
    if (shape is not None and array.shape != shape) or not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite numbers of shape {shape}")
    return array


def _box(window):
    w = _array(window, "window", (4,))
    if not (w[0] < w[2] and w[1] < w[3]):
        raise ValueError("window must have xmin < xmax and ymin < ymax")
    return w, box(*w)


def outcode(point, window):
    x, y = _array(point, "point", (2,))
    w, _ = _box(window)
    return (8 if y > w[3] else 4 if y < w[1] else 0) | (2 if x > w[2] else 1 if x < w[0] else 0)


def clip_line(p0, p1, window):
    a, b = _array(p0, "p0", (2,)), _array(p1, "p1", (2,))
    w, frame = _box(window)
    if np.array_equal(a, b):
        return (a.copy(), b.copy()) if frame.covers(Point(a)) else None
    piece = LineString([a, b]).intersection(frame)
    if piece.is_empty:
        return None
    coords = np.array(piece.coords) if piece.geom_type in ("LineString", "Point") else np.array(
        [c for g in piece.geoms for c in g.coords])
    # GEOS may return the piece either way round: order it along p0 -> p1.
    along = (coords - a) @ (b - a)
    start, end = coords[np.argmin(along)], coords[np.argmax(along)]
    return np.clip(start, w[:2], w[2:]), np.clip(end, w[:2], w[2:])


def clip_polygon(vertices, window):
    polygon = _array(vertices, "vertices")
    if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
        raise ValueError("vertices must have shape (n, 2), n >= 3")
    _, frame = _box(window)
    shape = Polygon(polygon)
    counter_clockwise = shape.exterior.is_ccw
    clipped = shape.intersection(frame)
    pieces = [g for g in getattr(clipped, "geoms", [clipped]) if g.geom_type == "Polygon"
              and g.area > 0]
    result = []
    for piece in pieces:
        ring = orient(piece, 1.0 if counter_clockwise else -1.0).exterior.coords
        # Each ring closes on its first vertex, so chaining rings adds only zero-area bridges.
        result.extend(list(ring))
    return np.array(result) if result else []
