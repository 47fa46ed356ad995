# base: vectorised
# expect: matrix_to_euler axis-order-reversed
"""Angles of R = Rx(a) Ry(b) Rz(c) for "xyz": the intrinsic reading of the order."""

_extrinsic = matrix_to_euler


def matrix_to_euler(R, order="xyz"):
    if order not in ORDERS:
        raise ValueError("order must be a Tait-Bryan order")
    return _extrinsic(R, order[::-1])[::-1]
