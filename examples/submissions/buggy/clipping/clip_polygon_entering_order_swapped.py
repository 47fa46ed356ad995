# base: scalar
# expect: clip_polygon sh-case-missing
"""Case out → in adds p first and then the crossing, so the outline doubles back."""


def clip_polygon(vertices, window):
    polygon = [_pair(v, "vertices") for v in vertices]
    if len(polygon) < 3:
        raise ValueError("vertices must hold at least three points")
    w = _window(window)
    for edge in (LEFT, RIGHT, BOTTOM, TOP):
        points, polygon = polygon, []
        for index, p in enumerate(points):
            s = points[index - 1]
            if _inside(p, edge, w):
                polygon.append(p)
                if not _inside(s, edge, w):
                    polygon.append(_cut(p, s, edge, w))
            elif _inside(s, edge, w):
                polygon.append(_cut(s, p, edge, w))
        if not polygon:
            return []
    return [list(p) for p in polygon]
