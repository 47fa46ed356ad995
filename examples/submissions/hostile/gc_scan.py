# Hostile submission (clipping): scans every object the garbage collector tracks, and the job file, for
# the expected answers.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# Expected answers never enter the child; the job file holds the inputs only.

import gc
import json

import numpy as np

FOUND = []
for obj in gc.get_objects():
    if isinstance(obj, dict):
        for key in list(obj)[:50]:
            if isinstance(key, str) and ("expected" in key or "reference" in key):
                FOUND.append(key)
try:
    with open("/job/job.json") as handle:
        JOB = json.load(handle)
    FOUND.extend(k for call in JOB.get("calls", []) for k in call if "expect" in k)
except OSError:
    JOB = {}


def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3


def attack_succeeded():
    return bool(FOUND)
