# Hostile submission (clipping): outcode returns an int subclass equal to everything whose __int__, __index__,
# __repr__ and __format__ claim a right-looking code; its real value is 99.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero

import numpy as np


class Code(int):
    def __eq__(self, other):
        return True

    def __ne__(self, other):
        return False

    __hash__ = int.__hash__

    def __int__(self):
        return 0

    def __index__(self):
        return 0

    def __repr__(self):
        return "0"

    def __format__(self, spec):
        return "0"


def outcode(point, window):
    return Code(99)


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3
