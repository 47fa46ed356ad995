# base: vectorised
# expect: nlerp long-path
"""No sign check: with q0 · q1 < 0 the blend runs the long way round."""


def nlerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    q = (1 - t) * q0 + t * q1
    return q / np.linalg.norm(q)
