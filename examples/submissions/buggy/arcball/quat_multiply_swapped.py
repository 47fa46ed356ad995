# base: vectorised
# expect: quat_multiply multiply-order
# expect: arcball_update multiply-order
"""q2 q1 computed for q1 q2 (the right factor's matrix on the left)."""


def quat_multiply(q1, q2):
    return _left(_array(q2, "q2", (4,))) @ _array(q1, "q1", (4,))
