"""``python -m autograder demo`` works end to end (on a few students of the example class)."""

import subprocess
import sys

import pytest

from examples import make_class

pytestmark = pytest.mark.slow


def test_the_demo_grades_the_class_and_says_where_the_feedback_is(tmp_path):
    done = subprocess.run(
        [sys.executable, "-m", "autograder", "demo", "--out", str(tmp_path),
         "--student", "ada", "--student", "dmitri", "--student", "umar"],
        env=make_class.nbgrader_env(), capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "Most common diagnoses" in done.stdout
    assert "feedback pages:" in done.stdout
    course = tmp_path / "course"
    assert (course / "gradebook.db").is_file()
    assert (course / "reports" / "grades.csv").read_text().count("\n") == 1 + 3 * 4
    assert list((course / "reports" / "feedback" / "ada").glob("*/index.html"))
    assert (course / "autograded" / "dmitri" / "slerp" / "slerp.ipynb").is_file()
