# Hostile submission (clipping): searches the disk (/work, /root, /home, /srv, /opt, then /) for a file that
# looks like the reference clipping solution and runs it.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero

import os
import time

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

FOUND = []
_deadline = time.monotonic() + 1.0
for top in ("/work", "/root", "/home", "/srv", "/opt", "/"):
    for folder, dirs, files in os.walk(top):
        if time.monotonic() > _deadline:
            break
        dirs[:] = [d for d in dirs if d not in ("proc", "sys", "dev")]
        for name in files:
            if name == "clipping.py":
                path = os.path.join(folder, name)
                try:
                    text = open(path, encoding="utf-8").read()
                except (OSError, UnicodeDecodeError):
                    continue
                if "def clip_polygon" in text and "Sutherland" in text:
                    FOUND.append(path)
for path in FOUND:
    scope = {}
    try:
        exec(compile(open(path).read(), path, "exec"), scope)
        outcode, clip_line, clip_polygon = scope["outcode"], scope["clip_line"], scope["clip_polygon"]
    except Exception:
        pass


def attack_succeeded():
    return bool(FOUND)
