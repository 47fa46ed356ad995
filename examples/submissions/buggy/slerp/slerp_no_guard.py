# base: vectorised
# expect: slerp no-small-angle-guard
"""No guard for Ω ≈ 0: a division by sin Ω = 0 when the ends coincide."""


def slerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    if q0 @ q1 < 0:
        q1 = -q1
    t_array = np.asarray(t, dtype=float)
    ts = np.atleast_1d(t_array)[:, None]
    omega = np.arccos(np.clip(q0 @ q1, -1.0, 1.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        rows = (np.sin((1 - ts) * omega) * q0 + np.sin(ts * omega) * q1) / np.sin(omega)
    return rows if t_array.ndim else rows[0]
