# base: vectorised
# expect: slerp lerp-not-slerp
"""slerp done as normalised lerp: the right path, but faster in the middle."""


def slerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    if q0 @ q1 < 0:
        q1 = -q1
    t_array = np.asarray(t, dtype=float)
    rows = np.multiply.outer(1 - np.atleast_1d(t_array), q0) + np.multiply.outer(
        np.atleast_1d(t_array), q1)
    rows /= np.linalg.norm(rows, axis=1, keepdims=True)
    return rows if t_array.ndim else rows[0]
