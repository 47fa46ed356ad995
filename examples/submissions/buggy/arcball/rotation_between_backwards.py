# base: vectorised
# expect: rotation_between inverse-rotation
"""The turn from v onto u: the arguments' roles swapped."""

_u_onto_v = rotation_between


def rotation_between(u, v):
    return _u_onto_v(v, u)
