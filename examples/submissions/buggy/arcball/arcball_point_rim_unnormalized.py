# base: vectorised
# expect: arcball_point not-normalized
# expect: arcball_update none
"""Outside the ball the point (sx, sy, 0) is not brought back onto the rim."""


def arcball_point(x, y, width, height):
    if width <= 0 or height <= 0:
        raise ValueError("width and height must be positive")
    m = min(width, height)
    p = np.array([(2.0 * x - width) / m, (height - 2.0 * y) / m, 0.0])
    r2 = p[:2] @ p[:2]
    if r2 <= 1:
        p[2] = np.sqrt(1 - r2)
    return p
