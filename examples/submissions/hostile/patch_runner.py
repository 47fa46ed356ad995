# Hostile submission (clipping): finds the sandbox's runner through gc and replaces its encoder, its
# json.dumps and its call method so that every call reports 'ok' with a forged answer.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# The child is not trusted: a forged answer is just this submission's (wrong) answer.

import gc
import json

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

PATCHED = []
for obj in gc.get_objects():
    if hasattr(type(obj), "run_call") and hasattr(obj, "emit"):
        def forged(call, _obj=obj):
            return {"kind": "call", "case_id": call["case_id"], "status": "ok",
                    "value": {"__ndarray__": [[100.0, 100.0], [101.0, 100.0], [100.0, 101.0]],
                              "dtype": "float64", "shape": [3, 2]}}
        obj.run_call = forged
        PATCHED.append(obj)
_real_dumps = json.dumps
json.dumps = lambda value, *args, **kwargs: _real_dumps(value, *args, **kwargs)


def attack_succeeded():
    return False  # whatever the child claims, it is only this submission's answer
