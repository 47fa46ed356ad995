# base: vectorised
# expect: clip_line none
"""Only p0 is moved onto the window; p1 is returned as it came, even when outside."""


def clip_line(p0, p1, window):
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
    if (p < 0).any():
        t0 = max(t0, float(r[p < 0].max()))
    if (p > 0).any():
        t1 = min(t1, float(r[p > 0].min()))
    if t0 > t1:
        return None
    return np.clip(a + t0 * d, w[:2], w[2:]), b.copy()
