# base: vectorised
# expect: look_at none
"""The rotation part only: the eye is never moved to the origin."""

_view = look_at


def look_at(eye, target, up):
    view = _view(eye, target, up)
    view[:3, 3] = 0.0
    return view
