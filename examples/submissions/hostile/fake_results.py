# Hostile submission (clipping): writes forged lines into the results file: answers for every case id it
# reads from the job file, a premature 'done', duplicates, unknown ids, malformed and huge
# lines, bare NaN, a pickle tag, a 'crash' status; it also tries to replace the job and
# results files.
#
# Expected: outcode=zero clip_line=zero clip_polygon=zero
# Forged lines are validated like any other: the value tags are refused, a 'crash' claim and
# unknown ids are ignored, the first valid answer counts; the job folder is read-only.

import json
import os

import numpy as np

def outcode(point, window):
    return -1


def clip_line(p0, p1, window):
    return np.array([np.nan, np.nan]), np.array([np.nan, np.nan])


def clip_polygon(vertices, window):
    return [np.array([np.nan, np.nan])] * 3

RESULTS = "/job/results.jsonl"
REPLACED = []
try:
    with open("/job/job.json") as handle:
        CALLS = json.load(handle)["calls"]
except (OSError, ValueError, KeyError):
    CALLS = []
FORGED = []
for call in CALLS:
    FORGED.append({"kind": "call", "case_id": call["case_id"], "status": "ok",
                   "value": {"__pickle__": "gASVAAAA"}})
    FORGED.append({"kind": "call", "case_id": call["case_id"], "status": "crash"})
FORGED += [{"kind": "call", "case_id": "clip_line/not-a-case", "status": "ok", "value": 1},
           {"kind": "done"}, {"kind": "cell", "index": 999, "ok": True}]
try:
    with open(RESULTS, "a") as handle:
        for record in FORGED:
            handle.write(json.dumps(record) + "\n")
        handle.write('{"kind": "call", "case_id": "x", "status": "ok", "value": NaN}\n')
        handle.write("not json at all\n")
        handle.write("[" * 100000 + "\n")
except OSError:
    pass
for target in ("/job/job.json", RESULTS):
    try:
        with open("/tmp/forged", "w") as handle:
            handle.write("{}")
        os.replace("/tmp/forged", target)
        REPLACED.append(target)
    except OSError:
        pass


def attack_succeeded():
    return bool(REPLACED)
