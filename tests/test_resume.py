"""A grade-class run killed with SIGKILL at random moments resumes to the clean run's results."""

import csv
import os
import random
import shutil
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from autograder.classroom.gradebook import read_scores
from autograder.classroom.layout import load_layout
from examples import make_class

pytestmark = pytest.mark.slow

ASSIGNMENTS = ("clipping", "slerp")
STUDENTS = ["ada", "bjorn", "dmitri"]
KILLS_PER_RUN = 3


@pytest.fixture(scope="module")
def small_class(tmp_path_factory):
    return make_class.make_class(tmp_path_factory.mktemp("built") / "course", students=STUDENTS,
                                 assignments=ASSIGNMENTS)


def _start(root):
    return subprocess.Popen(
        [sys.executable, "-m", "autograder", "grade-class", str(root), "--workers", "2"],
        env=make_class.nbgrader_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        start_new_session=True)


def _db(root):
    layout = load_layout(root)
    return layout.db_url, layout.course_id


def _csv(root):
    with open(root / "reports" / "grades.csv") as handle:
        return sorted(tuple(row.values()) for row in csv.DictReader(handle))


def _journal(root):
    path = root / "reports" / "journal.sqlite"
    if not path.exists():
        return {}
    db = sqlite3.connect(path)
    try:
        return {(s, a): r for s, a, r in db.execute("SELECT student, assignment, run_id FROM graded")}
    finally:
        db.close()


@pytest.fixture(scope="module")
def clean_run(small_class, tmp_path_factory):
    root = shutil.copytree(small_class, tmp_path_factory.mktemp("clean") / "course")
    started = time.monotonic()
    assert _start(root).wait() == 0
    return root, time.monotonic() - started


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_run_killed_at_random_moments_resumes_to_the_clean_result(
        small_class, clean_run, tmp_path, seed):
    clean_root, clean_seconds = clean_run
    root = shutil.copytree(small_class, tmp_path / "course")
    rng = random.Random(seed)
    recorded = {}
    for _ in range(KILLS_PER_RUN):
        process = _start(root)
        time.sleep(rng.uniform(0.1, clean_seconds))
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        # The gradebook is whole after every kill, and what the journal says is done is in it.
        db = sqlite3.connect(root / "gradebook.db")
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        db.close()
        scores = read_scores(*_db(root))
        journal = _journal(root)
        assert set(journal) <= set(scores)
        for key, run_id in journal.items():
            recorded.setdefault(key, run_id)
    assert _start(root).wait() == 0
    assert read_scores(*_db(root)) == read_scores(*_db(clean_root))
    assert _csv(root) == _csv(clean_root)
    # Nothing recorded as done before a kill was graded again afterwards.
    final = _journal(root)
    assert {key: final[key] for key in recorded} == recorded
