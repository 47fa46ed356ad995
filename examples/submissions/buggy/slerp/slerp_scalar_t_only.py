# base: scalar
# expect: slerp none
"""Only a single t is handled: an array of t raises."""


def slerp(q0, q1, t):
    q0, q1 = _unit(q0, "q0"), _unit(q1, "q1")
    q1 = _shorter(q0, q1)
    if float(t) == 0:
        return np.array(q0)
    return np.array(_slerp_one(q0, q1, float(t)))
