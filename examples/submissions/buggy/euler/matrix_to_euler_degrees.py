# base: vectorised
# expect: matrix_to_euler degrees
"""Angles handed back in degrees, as a viewer would show them."""

_radians = matrix_to_euler


def matrix_to_euler(R, order="xyz"):
    return np.degrees(_radians(R, order))
