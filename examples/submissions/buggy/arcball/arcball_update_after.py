# base: vectorised
# expect: arcball_update multiply-order
"""q_down ⊗ drag: the drag applied in the model's frame, before the earlier orientation."""


def arcball_update(q_down, start, current, width, height):
    drag = arcball_quat(arcball_point(*start, width, height),
                        arcball_point(*current, width, height))
    return quat_multiply(_unit(q_down, "q_down", 4), drag)
