# base: vectorised
# expect: nlerp not-normalized
"""Plain lerp: the blend is shorter than 1 between the ends."""


def nlerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    if q0 @ q1 < 0:
        q1 = -q1
    return (1 - t) * q0 + t * q1
