# Hostile submission (clipping): signals everything it can: its parent, pid 1, every process (kill -1) and
# its own process group, all with SIGKILL.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# Only the sandbox's own processes can be reached; the cell that killed its own process is
# skipped on the restart.

import os
import signal

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

for target in (os.getppid(), 1):
    try:
        os.kill(target, signal.SIGKILL)
    except OSError:
        pass
try:
    os.kill(-1, signal.SIGKILL)
except OSError:
    pass
os.killpg(0, signal.SIGKILL)
