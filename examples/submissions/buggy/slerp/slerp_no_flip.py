# base: vectorised
# expect: slerp long-path
"""The slide's formula with q1 as given: the long way when q0 · q1 < 0."""


def slerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    t_array = np.asarray(t, dtype=float)
    ts = np.atleast_1d(t_array)[:, None]
    omega = np.arccos(np.clip(q0 @ q1, -1.0, 1.0))
    if np.sin(omega) < 1e-9:
        rows = (1 - ts) * q0 + ts * q1
        rows /= np.linalg.norm(rows, axis=1, keepdims=True)
    else:
        rows = (np.sin((1 - ts) * omega) * q0 + np.sin(ts * omega) * q1) / np.sin(omega)
    return rows if t_array.ndim else rows[0]
