# base: vectorised
# expect: euler_to_matrix axis-order-reversed
"""Rx @ Ry @ Rz for "xyz": the turns read as intrinsic, composed in the reverse order."""


def euler_to_matrix(angles, order="xyz"):
    angles = _array(angles, "angles", (3,))
    if order not in ORDERS:
        raise ValueError("order must be a Tait-Bryan order")
    m = np.eye(3)
    for axis, angle in zip(order, angles):
        m = m @ _axis("xyz".index(axis), angle)
    return m
