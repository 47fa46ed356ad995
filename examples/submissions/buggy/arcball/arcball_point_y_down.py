# base: vectorised
# expect: arcball_point y-not-flipped
# expect: arcball_update y-not-flipped
"""Mouse y used as it comes: dragging up turns the model down."""


def arcball_point(x, y, width, height):
    if width <= 0 or height <= 0:
        raise ValueError("width and height must be positive")
    m = min(width, height)
    p = np.array([(2.0 * x - width) / m, (2.0 * y - height) / m, 0.0])
    r2 = p[:2] @ p[:2]
    if r2 <= 1:
        p[2] = np.sqrt(1 - r2)
        return p
    return p / np.sqrt(r2)
