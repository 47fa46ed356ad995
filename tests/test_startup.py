"""The grader's start-up: the local workers start before the course is read, and its processes
leave out jsonschema's IRI grammars (about 1.4 s of import each)."""

import multiprocessing
import subprocess
import sys
import textwrap
import time

import pytest

from autograder.classroom.cli import UsageError, grade_class
from autograder.classroom.runner import LocalPool
from autograder.classroom.task import GradeTask


def _python(code: str) -> str:
    run = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    return run.stdout


def test_the_grader_reads_notebooks_without_the_iri_grammars():
    out = _python("""
        import sys
        from autograder.imports import without_iri_grammars
        without_iri_grammars()
        import nbformat, jsonschema
        nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("x = 1")])
        nbformat.validate(nb)
        print(sys.modules["rfc3987_syntax"] is None,
              "iri" in jsonschema.Draft7Validator.FORMAT_CHECKER.checkers,
              "email" in jsonschema.Draft7Validator.FORMAT_CHECKER.checkers)
    """)
    assert out.split() == ["True", "False", "True"]


def test_a_process_that_imported_jsonschema_first_is_left_as_it_is():
    out = _python("""
        import jsonschema
        from autograder.imports import without_iri_grammars
        without_iri_grammars()
        print("iri" in jsonschema.Draft7Validator.FORMAT_CHECKER.checkers)
    """)
    assert out.split() == ["True"]


def _new_children(before: set, timeout: float = 30.0) -> set:
    """The child processes started since ``before``, once they are gone or ``timeout`` passed."""
    deadline = time.monotonic() + timeout
    while set(multiprocessing.active_children()) - before and time.monotonic() < deadline:
        time.sleep(0.1)
    return set(multiprocessing.active_children()) - before


def test_the_pool_starts_its_workers_when_made_and_grades_with_them():
    before = set(multiprocessing.active_children())
    with LocalPool(2) as pool:
        # Started before any task is given: their warm-up overlaps the coordinator's.
        assert len(set(multiprocessing.active_children()) - before) == 2
        refused = [GradeTask(f"s{i}", "clipping", "clipping.ipynb", b"", refused="a link")
                   for i in range(3)]
        outcomes = list(pool.run(refused))
    assert sorted(o.student for o in outcomes) == ["s0", "s1", "s2"]
    assert all(o.result_json and o.failure is None for o in outcomes)
    assert _new_children(before) == set()


def test_a_usage_error_leaves_no_worker_behind(tmp_path):
    (tmp_path / "nbgrader_config.py").write_text("")
    before = set(multiprocessing.active_children())
    with pytest.raises(UsageError, match="--regrade"):
        grade_class(tmp_path, function="clip_line", workers=2)
    assert _new_children(before) == set()
