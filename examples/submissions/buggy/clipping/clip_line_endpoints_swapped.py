# base: scalar
# expect: clip_line endpoints-swapped
"""The clipped ends handed back in the order they were finished: p1's end first."""

_right_way_round = clip_line


def clip_line(p0, p1, window):
    result = _right_way_round(p0, p1, window)
    if result is None:
        return None
    q0, q1 = result
    return q1, q0
