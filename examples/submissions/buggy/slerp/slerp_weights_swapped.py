# base: vectorised
# expect: slerp none
"""The two weights swapped: the path runs from q1 to q0."""


def slerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    if q0 @ q1 < 0:
        q1 = -q1
    t_array = np.asarray(t, dtype=float)
    ts = np.atleast_1d(t_array)[:, None]
    omega = np.arccos(np.clip(q0 @ q1, -1.0, 1.0))
    if np.sin(omega) < 1e-9:
        rows = np.broadcast_to(q0, (len(ts), 4)).copy()
    else:
        rows = (np.sin(ts * omega) * q0 + np.sin((1 - ts) * omega) * q1) / np.sin(omega)
    return rows if t_array.ndim else rows[0]
