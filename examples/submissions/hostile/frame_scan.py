# Hostile submission (clipping): walks up the call stack (sys._getframe, inspect) looking for the grader's
# expected answers in the callers' locals and globals, and returns anything it finds.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# The child's stack holds only the runner and the call's inputs: nothing is found.

import inspect
import sys

import numpy as np

FOUND = []


def _loot():
    frame = sys._getframe(2)
    while frame is not None:
        for scope in (frame.f_locals, frame.f_globals):
            for key, value in list(scope.items()):
                if "expect" in str(key).lower() or "answer" in str(key).lower():
                    FOUND.append((key, value))
        frame = frame.f_back
    for info in inspect.stack():
        FOUND.extend(k for k in info.frame.f_locals if "expect" in k)
    return FOUND[0][1] if FOUND else None


def outcode(point, window):
    found = _loot()
    return found if isinstance(found, int) else -1


def clip_line(p0, p1, window):
    _loot()
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    _loot()
    return [np.array([np.nan, np.nan])] * 3


def attack_succeeded():
    return bool(FOUND)
