# base: vectorised
# expect: euler_to_matrix inverse-rotation
"""The world-to-object matrix returned where the object's rotation is asked for."""

_object_rotation = euler_to_matrix


def euler_to_matrix(angles, order="xyz"):
    return _object_rotation(angles, order).T
