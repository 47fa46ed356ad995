# base: vectorised
# expect: clip_line boundary-outside
"""Liang–Barsky with strict tests: a segment lying on an edge is thrown away."""


def clip_line(p0, p1, window):
    a = _array(p0, "p0", (2,))
    b = _array(p1, "p1", (2,))
    w = _window(window)
    d = b - a
    p = np.array([-d[0], d[0], -d[1], d[1]])
    q = np.array([a[0] - w[0], w[2] - a[0], a[1] - w[1], w[3] - a[1]])
    if np.any((p == 0) & (q <= 0)):
        return None
    t0, t1 = 0.0, 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        r = q / p
    if (p < 0).any():
        t0 = max(t0, float(r[p < 0].max()))
    if (p > 0).any():
        t1 = min(t1, float(r[p > 0].min()))
    if t0 > t1:
        return None
    start = a + t0 * d if t0 > 0 else a.copy()
    end = a + t1 * d if t1 < 1 else b.copy()
    return np.clip(start, w[:2], w[2:]), np.clip(end, w[:2], w[2:])
