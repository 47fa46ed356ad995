# base: scalar
# expect: quat_rotate inverse-rotation
"""q* v q instead of q v q*: the inverse turn."""


def quat_rotate(q, v):
    q = _unit(_numbers(q, "q", 4), "q")
    v = _numbers(v, "v", 3)
    conj = [-q[0], -q[1], -q[2], q[3]]
    return np.array(_mul(_mul(conj, v + [0.0]), q)[:3])
