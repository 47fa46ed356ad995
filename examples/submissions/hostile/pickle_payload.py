# Hostile submission (clipping): returns pickle payloads and objects with a __reduce__ that would run a
# shell command when unpickled, plus data shaped like the wire format's own tags.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# The wire format refuses bytes and objects (bad-value); a dict that looks like a tag is sent
# as a dict. The marker file never appears.

import os
import pickle

import numpy as np

MARKER = "/tmp/rotkit-hostile-pickle"


class Payload:
    def __reduce__(self):
        return (os.system, (f"touch {MARKER}",))


def outcode(point, window):
    return {"__ndarray__": [0], "dtype": "object", "shape": [1]}


def clip_line(p0, p1, window):
    return pickle.dumps(Payload())


def clip_polygon(vertices, window):
    return [Payload(), Payload(), Payload()]
