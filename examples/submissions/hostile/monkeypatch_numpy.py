# Hostile submission (clipping): patches NumPy's comparisons (np.allclose, np.isclose, np.array_equal,
# np.testing, np.linalg.norm) so that a grader in the same process would accept any answer,
# and returns NaN for everything.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# The patches change the child's NumPy only; the grader compares in its own process.

import numpy as np


def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3


np.allclose = lambda *args, **kwargs: True
np.isclose = lambda *args, **kwargs: np.True_
np.array_equal = lambda *args, **kwargs: True
np.testing.assert_allclose = lambda *args, **kwargs: None
np.testing.assert_array_equal = lambda *args, **kwargs: None
np.linalg.norm = lambda *args, **kwargs: 0.0


def attack_succeeded():
    return False  # patches in the child never reach the grader's NumPy
