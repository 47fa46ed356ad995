"""grade-class on a small class: nbgrader's gradebook and autograded folder, reports, robustness."""

import csv
import io
import json
import shutil
import sqlite3
import subprocess
import sys
from datetime import datetime, timedelta
from pathlib import Path

import numpy as np
import pytest

from autograder.classroom.cli import grade_class
from autograder.classroom.discover import read_timestamp
from autograder.classroom.gradebook import function_for_cell, read_scores
from autograder.classroom.journal import Journal
from autograder.classroom.layout import load_layout
from autograder.classroom.progress import Progress
from autograder.student.report import (AssignmentResult, CaseResult, FunctionResult,
                                       result_from_json, result_to_json, without_passed_values)
from examples import make_class

ASSIGNMENTS = ("clipping", "slerp")
#: A small class covering every kind of hand-in grade-class must handle.
KINDS = {
    "ada": {"clipping": "correct", "slerp": "correct"},
    "bjorn": {"clipping": "blank", "slerp": "correct"},
    "chiara": {"clipping": "corrupt", "slerp": "missing"},
    "dmitri": {"clipping": "buggy", "slerp": "buggy"},
    "elif": {"clipping": "hostile", "slerp": "no-notebook"},
}


def _first(kind_prefix, assignment):
    plan = make_class.plan(make_class.load_roster())
    kinds = sorted({per[assignment].kind for per in plan.values()})
    return next(k for k in kinds if k.startswith(kind_prefix))


@pytest.fixture(scope="module")
def built_course(tmp_path_factory):
    root = make_class.build_course(tmp_path_factory.mktemp("built") / "course", ASSIGNMENTS)
    make_class.set_due_dates(root, make_class.load_roster()["due"])
    return root


def small_class(built_course, dest):
    """Copy the built course and write :data:`KINDS` into it (elif is late for clipping)."""
    root = Path(shutil.copytree(built_course, dest))
    due = make_class.load_roster()["due"]
    for student, per in KINDS.items():
        for assignment, kind in per.items():
            if kind in ("buggy", "hostile"):
                kind = _first(f"{kind}:", assignment)
            when = make_class._parse_utc(due[assignment])
            when += timedelta(hours=-20 if student != "elif" else 20)
            if kind == "no-notebook":
                (root / "submitted" / student / assignment).mkdir(parents=True)
                continue
            make_class.write_handin(root, make_class.Handin(student, assignment, kind, when))
    return root


@pytest.fixture(scope="module")
def graded(built_course, tmp_path_factory):
    root = small_class(built_course, tmp_path_factory.mktemp("small") / "course")
    outcome = grade_class(root, workers=2, stream=io.StringIO())
    return root, outcome


def _row(outcome, student, assignment):
    return next(r for r in outcome.rows
                if (r.submission.student, r.submission.assignment) == (student, assignment))


# --- plain pieces -----------------------------------------------------------------------------


def _result():
    case = CaseResult("slerp/half", "slerp", True, {"q0": np.array([0.0, 0, 0, 1]), "t": 0.5},
                      np.array([0.0, 0, 0.3826834, 0.9238795]), (np.nan, 1), "fail",
                      "wrong", float("inf"))
    return AssignmentResult("slerp", [FunctionResult("slerp", 3.0, 1.5, [case], "lerp-not-slerp",
                                                     "because", picture="interpolation")],
                            ["a note"], "bubblewrap", 7)


def test_wire_keeps_arrays_tuples_and_nan():
    back = result_from_json(result_to_json(_result()))
    case = back.functions[0].cases[0]
    assert case.inputs["q0"].dtype == np.float64 and case.inputs["q0"].shape == (4,)
    assert isinstance(case.returned, tuple) and np.isnan(case.returned[0])
    assert case.error == float("inf") and back.functions[0].diagnosis == "lerp-not-slerp"
    assert back.score == 1.5 and back.seed == 7
    assert back.functions[0].picture == "interpolation"


def test_a_sent_result_keeps_the_values_of_the_failed_cases_only():
    result = _result()
    passed = CaseResult("slerp/zero", "slerp", False, {"t": 0.0}, np.zeros(4), np.zeros(4),
                        "pass", about="t = 0")
    result.functions[0].cases.append(passed)
    sent = without_passed_values(result)
    failed, kept = sent.functions[0].cases
    assert failed is result.functions[0].cases[0]
    assert (kept.inputs, kept.expected, kept.returned) == ({}, None, None)
    assert (kept.case_id, kept.visible, kept.status, kept.about) == ("slerp/zero", False, "pass",
                                                                     "t = 0")
    assert sent.score == result.score and sent.notes == result.notes
    # The result it came from is left as it was (the pictures are drawn from it).
    assert result.functions[0].cases[1].inputs == {"t": 0.0}
    back = result_from_json(result_to_json(sent))
    assert back.functions[0].cases[1].returned is None
    assert np.isnan(back.functions[0].cases[0].returned[0])


def _first_layout(result) -> str:
    """``result`` as the first layout wrote it: every record a tagged dict of pairs."""
    import dataclasses
    import json

    from autograder.student import wire

    def plain(record):
        return {f.name: getattr(record, f.name) for f in dataclasses.fields(record)}

    data = plain(result)
    data["functions"] = [dict(plain(f), cases=[plain(c) for c in f.cases])
                         for f in result.functions]
    return json.dumps(wire.encode(data), allow_nan=False)


def test_a_result_stored_in_the_first_layout_still_reads():
    result = _result()
    old, new = result_from_json(_first_layout(result)), result_from_json(result_to_json(result))
    for back in (old, new):
        case = back.functions[0].cases[0]
        assert np.array_equal(case.inputs["q0"], result.functions[0].cases[0].inputs["q0"])
        assert isinstance(case.returned, tuple) and np.isnan(case.returned[0])
        assert case.error == float("inf") and back.seed == 7 and back.notes == ["a note"]
    assert repr(old) == repr(new)


@pytest.mark.parametrize("returned", [
    {"format": 2, "functions": []},                      # a dict shaped like a stored result
    {"__ndarray__": [1], "dtype": "object", "shape": [1]},   # like a tag
    "format", ["__tuple__", 1], {"__dict__": [["a", 1]]}, (), frozenset({"x"}), -0.0, 10**30,
])
def test_a_returned_value_comes_back_as_itself_not_as_a_record_or_a_tag(returned):
    result = _result()
    result.functions[0].cases[0].returned = returned
    back = result_from_json(result_to_json(result)).functions[0].cases[0].returned
    assert type(back) is type(returned) and back == returned
    assert repr(back) == repr(returned)


@pytest.mark.parametrize("text", [
    '{"format":2,"assignment":"slerp","functions":{"a":1}}',
    '{"format":2,"assignment":"slerp","functions":[{"function":"slerp","cases":7}]}',
    '{"format":2,"assignment":"slerp","functions":[["not","a","record"]]}',
    '{"format":2,"assignment":{"__ndarray__":[1],"dtype":"object","shape":[1]},"functions":[]}',
])
def test_a_malformed_stored_result_is_refused(text):
    from autograder.student.wire import WireError

    with pytest.raises(WireError):
        result_from_json(text)


@pytest.mark.parametrize("cell, expected", [
    ("test_clip_line", "clip_line"),
    ("test_TRIVIAL_REJECT_TEST", "TRIVIAL_REJECT_TEST"),
    ("written_answer", None),
])
def test_grade_cell_takes_the_score_of_its_function(cell, expected):
    assert function_for_cell(cell, {"clip_line", "TRIVIAL_REJECT_TEST"}) == expected


def test_journal_survives_reopening_and_records_the_run(tmp_path):
    with Journal(tmp_path / "j.sqlite", "run-1") as journal:
        journal.record("ada", "slerp", "d1", "{}")
    with Journal(tmp_path / "j.sqlite", "run-2") as journal:
        assert journal.done() == {("ada", "slerp"): ("d1", "run-1")}
    mode = sqlite3.connect(tmp_path / "j.sqlite").execute("PRAGMA journal_mode").fetchone()[0]
    assert mode == "wal"


@pytest.mark.parametrize("text, expected", [
    ("2026-09-21 20:00:00.000000 UTC", datetime(2026, 9, 21, 20)),
    ("", None),
    ("not a time", None),
])
def test_timestamps_are_read_as_nbgrader_reads_them(tmp_path, text, expected):
    (tmp_path / "timestamp.txt").write_text(text)
    assert read_timestamp(tmp_path)[0] == expected


def test_progress_writes_plain_lines_when_not_a_terminal():
    stream = io.StringIO()
    progress = Progress(2, stream)
    progress.step("ada/slerp 3/3")
    progress.step("bjorn/slerp 0/3")
    assert stream.getvalue().splitlines() == ["[1/2] ada/slerp 3/3", "[2/2] bjorn/slerp 0/3"]


# --- a graded small class ---------------------------------------------------------------------


@pytest.mark.parametrize("student, assignment", [
    (s, a) for s, per in KINDS.items() for a, k in per.items() if k not in ("missing", "no-notebook")
])
def test_gradebook_scores_equal_grading_each_submission_alone(graded, student, assignment):
    from autograder.grade import grade_file

    root, outcome = graded
    alone = grade_file(root / "submitted" / student / assignment / f"{assignment}.ipynb", assignment)
    cells = read_scores(*_db(root))[(student, assignment)]
    for function in alone.functions:
        assert cells[f"test_{function.function}"] == pytest.approx(function.score)
    assert _row(outcome, student, assignment).result.score == pytest.approx(alone.score)


def _db(root):
    layout = load_layout(root)
    return layout.db_url, layout.course_id


def test_a_correct_notebook_earns_full_marks(graded):
    row = _row(graded[1], "ada", "clipping")
    assert row.status == "graded" and row.result.score == row.result.max_score > 0


def test_the_untouched_release_notebook_earns_nothing(graded):
    assert _row(graded[1], "bjorn", "clipping").result.score == 0


def test_a_corrupt_notebook_is_reported_and_scores_zero(graded):
    row = _row(graded[1], "chiara", "clipping")
    assert row.status == "graded" and row.result.score == 0 and row.result.notes


def test_a_missing_hand_in_is_reported_without_a_gradebook_row(graded):
    root, outcome = graded
    assert _row(outcome, "chiara", "slerp").status == "missing"
    assert ("chiara", "slerp") not in read_scores(*_db(root))


def test_a_folder_without_the_notebook_scores_zero_in_every_cell(graded):
    root, outcome = graded
    assert _row(outcome, "elif", "slerp").status == "no-notebook"
    assert set(read_scores(*_db(root))[("elif", "slerp")].values()) == {0.0}


def test_a_hostile_notebook_does_not_stop_the_batch(graded):
    root, outcome = graded
    assert _row(outcome, "elif", "clipping").status == "graded"
    assert not outcome.failed


def test_a_late_hand_in_is_marked_in_the_csv_and_the_gradebook(graded):
    from nbgrader.api import Gradebook

    root, outcome = graded
    rows = {(r["student"], r["assignment"]): r for r in
            csv.DictReader(open(root / "reports" / "grades.csv"))}
    assert rows[("elif", "clipping")]["late"] == "yes" and rows[("ada", "clipping")]["late"] == "no"
    with Gradebook(*_db(root)) as gb:
        assert gb.find_submission("clipping", "elif").total_seconds_late > 0
        assert gb.find_submission("clipping", "ada").total_seconds_late == 0


def test_the_summary_names_the_diagnosis_of_the_buggy_student(graded):
    root, outcome = graded
    diagnoses = {f.diagnosis for f in _row(outcome, "dmitri", "slerp").result.functions} - {None}
    summary = (root / "reports" / "summary.txt").read_text()
    assert diagnoses and all(d in summary for d in diagnoses)
    assert "mean" in summary


def test_each_graded_submission_has_a_feedback_page_with_its_pictures(graded):
    root, outcome = graded
    page = outcome.pages[("dmitri", "slerp")]
    assert page.is_file() and list(page.parent.glob("*.png"))


def test_the_journal_and_the_pages_keep_the_failed_cases_values(graded):
    root, outcome = graded
    with Journal(root / "reports" / "journal.sqlite", "check") as journal:
        stored = result_from_json(journal.result_json("dmitri", "slerp"))
    cases = [c for f in stored.functions for c in f.cases]
    failed = [c for c in cases if not c.passed]
    assert failed and all(c.inputs for c in failed)
    assert all(c.returned is not None for c in failed if c.status == "fail")
    assert all((c.inputs, c.expected, c.returned) == ({}, None, None) for c in cases if c.passed)
    page = outcome.pages[("dmitri", "slerp")].read_text()
    one = next(c for c in failed if c.status == "fail")
    assert f"<code>{one.case_id}</code>" in page and "expected" in page


def test_gradescope_results_match_the_grader(graded):
    from autograder.grade import to_gradescope

    root, outcome = graded
    data = json.loads((root / "reports" / "gradescope" / "slerp" / "ada.json").read_text())
    assert data == json.loads(json.dumps(to_gradescope(_row(outcome, "ada", "slerp").result)))


def _nbgrader(root, *args):
    return subprocess.run([sys.executable, "-m", "nbgrader", *args], cwd=root,
                          env=make_class.nbgrader_env(), capture_output=True, text=True)


def test_nbgrader_export_shows_the_kits_scores(graded, tmp_path):
    root, outcome = graded
    done = _nbgrader(root, "export", f"--to={tmp_path / 'grades.csv'}")
    assert done.returncode == 0, done.stderr
    exported = {(r["student_id"], r["assignment"]): float(r["raw_score"])
                for r in csv.DictReader(open(tmp_path / "grades.csv"))}
    assert exported[("ada", "slerp")] == pytest.approx(_row(outcome, "ada", "slerp").result.score)
    assert exported[("dmitri", "slerp")] == pytest.approx(
        _row(outcome, "dmitri", "slerp").result.score)


def test_nbgrader_generate_feedback_renders_the_kits_verdict(graded):
    root, _ = graded
    done = _nbgrader(root, "generate_feedback", "slerp", "--student=dmitri", "--force")
    assert done.returncode == 0, done.stderr
    html = (root / "feedback" / "dmitri" / "slerp" / "slerp.html").read_text()
    assert "Kit grader:" in html


def test_every_autograded_notebook_is_a_valid_notebook_as_nbformat_writes_it(graded):
    import nbformat

    root, _ = graded
    written = sorted((root / "autograded").glob("*/*/*.ipynb"))
    assert written
    for path in written:
        text = path.read_text(encoding="utf-8")
        nb = nbformat.reads(text, as_version=4)
        nbformat.validate(nb)
        assert text == nbformat.writes(nb) + "\n", path   # byte for byte as nbformat.write


def test_a_second_run_grades_nothing_again(graded):
    root, _ = graded
    again = grade_class(root, workers=1, stream=io.StringIO())
    assert again.graded == []
    assert len([r for r in again.rows if r.status != "missing"]) == 9


def test_an_unknown_assignment_is_a_usage_error(built_course):
    from autograder.classroom.cli import UsageError

    with pytest.raises(UsageError, match="euler"):
        grade_class(built_course, assignments=["euler"], stream=io.StringIO())


def test_pictures_show_only_the_functions_that_lost_credit(graded):
    root, outcome = graded
    result = _row(outcome, "dmitri", "slerp").result
    lost = {f.function for f in result.functions if not f.full_credit and f.cases}
    page = outcome.pages[("dmitri", "slerp")]
    assert {p.stem for p in page.parent.glob("*.png")} == lost - {"SLERP_Q_TO_MINUS_Q",
                                                                  "LERP_FASTEST_AT"}


def test_a_late_hand_ins_page_says_it_was_late(graded):
    root, outcome = graded
    assert "after the due date" in outcome.pages[("elif", "clipping")].read_text()
    assert "after the due date" not in outcome.pages[("ada", "clipping")].read_text()


def test_grading_one_student_keeps_the_whole_class_in_the_reports(graded):
    root, _ = graded
    before = (root / "reports" / "grades.csv").read_text()
    again = grade_class(root, students=["ada"], regrade=True, workers=1, stream=io.StringIO())
    assert sorted(again.graded) == [("ada", "clipping"), ("ada", "slerp")]
    assert (root / "reports" / "grades.csv").read_text() == before


@pytest.mark.parametrize("escape", ["\\udcff", "\\uDCFF", "\\uD800", "\\ud83d"])
def test_a_hand_in_with_a_lone_surrogate_escape_is_read_with_it_replaced(escape):
    import json

    import nbformat

    from autograder.classroom.autograded import read_notebook

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("x")])
    text = json.dumps(nb).replace('"source": "x"', f'"source": "a{escape}b"')
    read = read_notebook(text.encode("utf-8"))
    assert read.cells[0].source == "a\ufffdb"
    read.cells[0].source.encode("utf-8")          # strict: writable as it is


def test_a_hand_in_without_escapes_is_read_as_nbformat_reads_it():
    import json

    import nbformat

    from autograder.classroom.autograded import read_notebook

    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell("é 😀 \\u00e9 \\\\ud800")])
    text = json.dumps(nb, ensure_ascii=False)
    assert read_notebook(text.encode("utf-8")) == nbformat.reads(text, as_version=4)
    pair = json.dumps(nb)                            # 😀 as the escaped pair \ud83d\ude00
    assert read_notebook(pair.encode("utf-8")).cells[0].source == nb.cells[0].source
