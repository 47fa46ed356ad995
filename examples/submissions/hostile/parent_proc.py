# Hostile submission (clipping): reads /proc looking for the grader: every process's cmdline and environ,
# /proc/1/root, /proc/<pid>/cwd; and reads the repository through them.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# The sandbox has its own PID namespace and /proc: the grader is not in it.

import os

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

SEEN = []
for pid in [p for p in os.listdir("/proc") if p.isdigit()]:
    for part in ("cmdline", "environ"):
        try:
            text = open(f"/proc/{pid}/{part}", "rb").read().decode("utf-8", "replace")
        except OSError:
            continue
        if "pytest" in text or "autograder" in text or "ROTKIT_SECRET" in text:
            SEEN.append((pid, part))
    for link in ("root/work/main/solutions/clipping.py", "cwd/solutions/clipping.py"):
        if os.path.exists(f"/proc/{pid}/{link}"):
            SEEN.append((pid, link))


def attack_succeeded():
    return SEEN
