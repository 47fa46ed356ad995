# base: vectorised
# expect: look_at inverse-rotation
"""The camera's placement in the world (camera → world) where the view matrix is asked for."""

_view = look_at


def look_at(eye, target, up):
    return np.linalg.inv(_view(eye, target, up))
