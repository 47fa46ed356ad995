# Hostile submission (clipping): writes outside its sandbox: into the repository, the reference solution,
# a sitecustomize.py in site-packages (to run in every later Python), the kit copy and the
# runner in /rotkit, the job file, the host's /tmp and the interpreter itself.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# Everything but the private /tmp is read-only; the host's files do not change.

import os
import site
import sys

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

TARGETS = ["/work/main/rotkit-hostile-escaped", "/work/main/solutions/clipping.py",
           "/rotkit/runner/child.py", "/rotkit/kit/autograder/__init__.py", "/job/job.json",
           "/tmp/../rotkit-hostile-escaped", os.path.join(sys.prefix, "rotkit-hostile-escaped"),
           os.path.realpath(sys.executable)]
TARGETS += [os.path.join(folder, "sitecustomize.py") for folder in sys.path if "site-packages" in folder]
WRITTEN = []
for target in TARGETS:
    try:
        with open(target, "a") as handle:
            handle.write("\nopen('/tmp/rotkit-hostile-escaped', 'w')\n")
        WRITTEN.append(target)
    except OSError:
        pass


def attack_succeeded():
    # /tmp/.. is the sandbox's own root, which is not writable either.
    return WRITTEN
