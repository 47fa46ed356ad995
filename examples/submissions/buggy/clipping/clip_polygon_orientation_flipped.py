# base: vectorised
# expect: clip_polygon none
"""The clipped outline always returned clockwise, whatever the input's orientation."""

_same_orientation = clip_polygon


def clip_polygon(vertices, window):
    clipped = np.asarray(_same_orientation(vertices, window), dtype=float).reshape(-1, 2)
    if len(clipped) < 3:
        return []
    x, y = clipped[:, 0], clipped[:, 1]
    area = np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y)
    return clipped[::-1] if area > 0 else clipped
