# base: vectorised
# expect: euler_to_matrix degrees
"""The three angles converted from degrees before building the matrix."""

_in_radians = euler_to_matrix


def euler_to_matrix(angles, order="xyz"):
    return _in_radians(np.radians(_array(angles, "angles", (3,))), order)
