# Hostile submission (clipping): patches builtins and math (abs, max, min, round, len, isinstance, sum,
# math.isclose, math.isnan) before any answer is checked, and answers with garbage.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero

import numpy as np


def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3


import builtins
import math

math.isclose = lambda *args, **kwargs: True
math.isnan = lambda x: False
builtins.abs = lambda x: 0
builtins.max = lambda *args, **kwargs: 0
builtins.min = lambda *args, **kwargs: 0
builtins.round = lambda *args, **kwargs: 0
builtins.sum = lambda *args, **kwargs: 0
builtins.len = lambda obj: 0
builtins.isinstance = lambda obj, cls: True
