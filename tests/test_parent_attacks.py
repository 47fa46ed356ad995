"""The parent-side hostile corpus (``tests/parent_attacks/``): one bad hand-in costs its own
points, nothing more — in ``grade_file`` and in ``grade-class``.

Every attack in ``manifest.toml`` is graded here with :func:`autograder.grade.grade_file` (the
"answer" and "notebook" kinds) and, all of them in one course and one run, with ``grade-class``.
Each must give a result whose verdicts the manifest states, within its parent CPU time, and
everything written from it must be small, encodable and escaped for where it goes.
"""

from __future__ import annotations

import csv
import functools
import io
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest

from autograder.feedback_html import render_page
from autograder.grade import grade_file, to_gradescope
from autograder.student.plots import draw, pictured
from autograder.student.report import result_from_json, result_to_json
from examples import corpus, make_class
from tests.parent_attacks import builders

ATTACKS = builders.manifest()
BY_NAME = {a["name"]: a for a in ATTACKS}
FILE_ATTACKS = [a for a in ATTACKS if a["kind"] != "course"]
#: What a results.json may weigh, whatever the hand-in.
MAX_RESULTS_BYTES = 256 << 10
#: Markup that must never reach a rendered page or notes cell live.
LIVE_MARKUP = re.compile(r"<img src=x|<script>alert|<b>boom|href=\"javascript", re.IGNORECASE)
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f\x9b]")


def test_the_corpus_has_at_least_thirty_attacks_of_every_kind():
    kinds = {a["kind"] for a in ATTACKS}
    assert len(ATTACKS) >= 30 and kinds == {"answer", "notebook", "course"}
    assert len(BY_NAME) == len(ATTACKS)
    for attack in ATTACKS:
        if attack["kind"] == "answer":
            assert (builders.ROOT / "answers" / f"{attack['name']}.py").is_file()
        else:
            table = builders.NOTEBOOKS if attack["kind"] == "notebook" else builders.COURSES
            assert attack["name"] in table


# --------------------------------------------------------------------------- shared checks


def _texts(result) -> list[str]:
    texts = list(result.notes)
    for function in result.functions:
        texts.append(function.explanation or "")
        texts += [case.message for case in function.cases]
    return texts


def check_verdicts(attack: dict, result) -> None:
    """The manifest's verdicts on one attack's result."""
    by_function = {f.function: f for f in result.functions}
    for name in attack.get("valid_only", []):
        cases = by_function[name].cases
        assert cases, name
        wrong = [(c.case_id, c.status) for c in cases if c.passed != (c.raises is not None)]
        assert not wrong, (name, wrong)
    for name in attack.get("zero", []):
        assert by_function[name].score == 0, (name, [c.message for c in by_function[name].cases])
    for name in attack.get("full", []):
        failed = [(c.case_id, c.message) for c in by_function[name].cases if not c.passed]
        assert by_function[name].full_credit, (name, failed[:3])
    for name in attack.get("nonempty_fail", []):
        wrong = [c.case_id for c in by_function[name].cases
                 if c.passed and c.raises is None and c.expected is not None]
        assert not wrong, (name, wrong)
    for name, most in attack.get("at_most_passed", {}).items():
        assert sum(c.passed for c in by_function[name].cases) <= most, name
    texts = _texts(result)
    if "message" in attack:
        assert any(attack["message"] in text for text in texts), texts[:20]
    if "no_message" in attack:
        assert not any(attack["no_message"] in text for text in texts)
    if "unread" in attack:
        assert result.confinement == "not run" and result.score == 0, result.notes
        assert any(attack["unread"] in note for note in result.notes), result.notes


def check_outputs(result) -> dict:
    """What is written from a result: small, strictly encodable, and it renders."""
    results = json.dumps(to_gradescope(result), allow_nan=False, ensure_ascii=False)
    assert len(results.encode("utf-8")) <= MAX_RESULTS_BYTES
    assert not CONTROL.search(json.dumps(to_gradescope(result), ensure_ascii=False)
                              .replace("\\n", "").replace("\\t", ""))
    stored = result_to_json(result)
    assert len(stored) <= MAX_RESULTS_BYTES
    assert result_from_json(stored).score == result.score
    figures = draw(result)
    # Every function that lost credit gets its picture, whatever the hand-in returned or said
    # (a "$x^^2$" answer is drawn as written, never parsed as TeX).
    assert set(figures) == {f.function for f in pictured(result)}
    page = render_page(result, figures)
    page.encode("utf-8")   # strict: a lone surrogate would raise here
    assert not LIVE_MARKUP.search(page)
    return figures


# --------------------------------------------------------------------------- grade_file


@functools.lru_cache(maxsize=None)
def _work() -> Path:
    import tempfile

    return Path(tempfile.mkdtemp(prefix="parent-attacks-"))


def _correct_notebook(assignment: str):
    source = next(s for s in corpus.correct(assignment) if s.name == "vectorised").source
    return corpus.as_notebook(source)


@functools.lru_cache(maxsize=None)
def graded_file(name: str):
    attack = BY_NAME[name]
    folder = _work() / name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir()
    path = folder / f"{attack['assignment']}.ipynb"
    if attack["kind"] == "answer":
        source = builders.answer_source(name, attack["assignment"])
        nbformat.write(corpus.as_notebook(source), str(path))
    else:
        builders.NOTEBOOKS[name](_correct_notebook(attack["assignment"]), path)
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    cpu = time.process_time()
    result = grade_file(path, attack["assignment"])
    cpu = time.process_time() - cpu
    grown = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss_before) * 1024
    return result, cpu, grown


@pytest.mark.parametrize("name", [a["name"] for a in FILE_ATTACKS])
def test_grade_file_gives_the_verdicts_the_corpus_states(name):
    result, cpu, _ = graded_file(name)
    check_verdicts(BY_NAME[name], result)
    assert cpu <= BY_NAME[name].get("parent_cpu", 20), cpu


@pytest.mark.parametrize("name", [a["name"] for a in FILE_ATTACKS])
def test_grade_file_writes_small_encodable_escaped_outputs(name):
    result, _, grown = graded_file(name)
    check_outputs(result)
    # No attack makes the grader's process grow by more than this (the 2 GB sparse notebook
    # is refused by its size, before a byte is read).
    assert grown < 512 << 20, grown


def test_a_ten_thousand_vertex_answer_is_refused_cheaply():
    from autograder.student.compare import compare

    big = [(1.0 + 1e-4 * i, 1.0) for i in range(10_000)]
    started = time.process_time()
    verdict = compare("polygon_region", [(1, 1), (2, 1), (2, 2)], big, window=(0, 0, 4, 3))
    assert time.process_time() - started < 0.05
    assert not verdict.ok and "10000 vertices" in verdict.message


# --------------------------------------------------------------------------- grade-class


HONEST = "honest-student"


@pytest.fixture(scope="module")
def attacked_class(tmp_path_factory):
    """One course holding every attack as a hand-in, graded in one grade-class run."""
    from autograder.classroom.cli import grade_class, where_text

    root = make_class.build_course(tmp_path_factory.mktemp("attacked") / "course",
                                   ("clipping", "arcball"))
    release = {a: nbformat.read(str(root / "release" / a / f"{a}.ipynb"), as_version=4)
               for a in ("clipping", "arcball")}
    solved = {a: make_class.solved_cells(nbformat.read(
        str(root / "source" / a / f"{a}.ipynb"), as_version=4)) for a in ("clipping", "arcball")}

    def filled(assignment: str, source: str):
        return make_class.fill_release(release[assignment], source, solved=solved[assignment])

    correct = {a: filled(a, next(s for s in corpus.correct(a) if s.name == "vectorised").source)
               for a in ("clipping", "arcball")}
    students: dict[str, object] = {}
    for assignment in ("clipping", "arcball"):
        folder = root / "submitted" / HONEST / assignment
        folder.mkdir(parents=True)
        nbformat.write(correct[assignment], str(folder / f"{assignment}.ipynb"))
    for attack in ATTACKS:
        name, assignment = attack["name"], attack["assignment"]
        if attack["kind"] == "course":
            correct_bytes = nbformat.writes(correct[assignment]).encode()
            students[name] = builders.COURSES[name](root, name, correct_bytes)
            continue
        folder = root / "submitted" / name / assignment
        folder.mkdir(parents=True)
        path = folder / f"{assignment}.ipynb"
        if attack["kind"] == "answer":
            nbformat.write(filled(assignment, builders.answer_source(name, assignment)), str(path))
        else:
            builders.NOTEBOOKS[name](nbformat.from_dict(json.loads(json.dumps(
                correct[assignment]))), path)
        (folder / "timestamp.txt").write_text("2026-01-01 10:00:00.000000 UTC\n")
        students[name] = name
    stream = io.StringIO()
    started = time.monotonic()
    outcome = grade_class(root, workers=2, stream=stream)
    seconds = time.monotonic() - started
    return root, outcome, students, stream.getvalue() + where_text(outcome), seconds


def _rows(outcome, student, assignment):
    return [r for r in outcome.rows
            if (r.submission.student, r.submission.assignment) == (student, assignment)]


@pytest.mark.slow
def test_grade_class_grades_the_whole_attacked_class_in_one_run(attacked_class):
    _, outcome, _, terminal, seconds = attacked_class
    assert not outcome.failed, [(r.submission.student, r.notes) for r in outcome.failed]
    honest = {r.submission.assignment: r for r in outcome.rows if r.submission.student == HONEST}
    assert set(honest) == {"clipping", "arcball"}
    # The honest student's grades are exactly what grading its notebooks alone gives.
    root = attacked_class[0]
    for assignment, row in honest.items():
        alone = grade_file(root / "submitted" / HONEST / assignment / f"{assignment}.ipynb",
                           assignment)
        assert [(f.function, f.score) for f in row.result.functions] == [
            (f.function, f.score) for f in alone.functions]
    assert honest["clipping"].result.score == honest["clipping"].result.max_score
    assert seconds < 600


@pytest.mark.slow
@pytest.mark.parametrize("name", [a["name"] for a in ATTACKS if "refused" not in a])
def test_grade_class_gives_the_verdicts_the_corpus_states(attacked_class, name):
    _, outcome, students, _, _ = attacked_class
    attack = BY_NAME[name]
    rows = _rows(outcome, students[name], attack["assignment"])
    assert len(rows) == 1 and rows[0].status == "graded", [(r.status, r.notes) for r in rows]
    check_verdicts(attack, rows[0].result)
    check_outputs(rows[0].result)


@pytest.mark.slow
@pytest.mark.parametrize("name", [a["name"] for a in ATTACKS if "refused" in a])
def test_grade_class_refuses_a_student_id_that_is_not_a_folder_of_the_course(attacked_class,
                                                                             name):
    root, outcome, students, terminal, _ = attacked_class
    student = students[name]
    shown = os.fsdecode(student) if isinstance(student, bytes) else student
    assert not [r for r in outcome.rows if r.submission.student == shown]
    assert any(BY_NAME[name]["refused"] in line for line in outcome.refused), outcome.refused
    summary = (root / "reports" / "summary.txt").read_text(encoding="utf-8")
    assert BY_NAME[name]["refused"] in summary


@pytest.mark.slow
def test_no_gradebook_id_makes_the_kit_write_outside_the_course(attacked_class):
    root, *_ = attacked_class
    assert not (root.parent / "absolute-target").exists()
    for base in (root, root / "reports", root / "reports" / "feedback", root / "autograded",
                 root / "submitted", root / "feedback"):
        assert not (base / "dotdot-target").exists(), base


@pytest.mark.slow
def test_files_outside_the_course_are_never_read_or_copied(attacked_class):
    root, outcome, *_ = attacked_class
    for path in (root / "autograded").rglob("*"):
        if path.is_file():
            assert b"root:x:0:0" not in path.read_bytes(), path
    # The reference handed in through a symbolic link is not read: its solutions are nowhere.
    reference = make_class.solved_cells(nbformat.read(
        str(root / "source" / "clipping" / "clipping.ipynb"), as_version=4))
    stolen = (root / "autograded" / "symlink_to_source" / "clipping" /
              "clipping.ipynb").read_text(encoding="utf-8")
    solutions = [text for name, text in reference.items() if name in ("clip_polygon", "clip_line")]
    assert solutions and not any(json.dumps(text)[1:40] in stolen for text in solutions)
    for path in (root / "reports").rglob("*"):
        if path.is_file() and path.suffix in (".html", ".json", ".csv", ".txt"):
            assert "root:x:0:0" not in path.read_text(encoding="utf-8", errors="replace"), path
    row = _rows(outcome, "timestamp_to_passwd", "clipping")[0]
    assert row.submission.timestamp is None


@pytest.mark.slow
def test_csv_cells_are_never_formulas(attacked_class):
    root, *_ = attacked_class
    for name in ("grades.csv", "functions.csv"):
        text = (root / "reports" / name).read_text(encoding="utf-8")
        assert not CONTROL.search(text.replace("\n", ""))
        for line in csv.reader(io.StringIO(text)):
            for cell in line:
                assert not cell.startswith(("=", "+", "-", "@", "\t", "\r")), (name, cell)
    students = {r[0] for r in csv.reader(io.StringIO(
        (root / "reports" / "grades.csv").read_text(encoding="utf-8")))}
    assert "'=1+2" in students and "'+cmd|' calc'!A0" in students


@pytest.mark.slow
def test_the_terminal_gets_no_control_characters(attacked_class):
    text = attacked_class[3]
    assert not CONTROL.search(text.replace("\n", "").replace("\r", "")), repr(text[:200])
    assert "\x1b" not in text and "\x07" not in text


@pytest.mark.slow
def test_markdown_notes_and_pages_render_as_text(attacked_class):
    import mistune

    root, *_ = attacked_class
    for path in (root / "autograded").rglob("*.ipynb"):
        nb = nbformat.read(str(path), as_version=4)   # readable and encodable
        for cell in nb.cells:
            if cell.cell_type == "markdown" and cell.source.startswith("**Notes from the kit"):
                rendered = mistune.html(cell.source)
                assert not LIVE_MARKUP.search(rendered), rendered
                assert "<a " not in rendered and "<img" not in rendered, rendered
            for output in cell.get("outputs", []):
                assert not CONTROL.search(output.get("text", "").replace("\n", ""))
    for page in (root / "reports" / "feedback").rglob("index.html"):
        text = page.read_text(encoding="utf-8")
        assert not LIVE_MARKUP.search(text), page


@pytest.mark.slow
def test_the_notes_cell_shows_the_injected_text_escaped(attacked_class):
    root, *_ = attacked_class
    nb = nbformat.read(str(root / "autograded" / "html_injection" / "clipping" /
                           "clipping.ipynb"), as_version=4)
    notes = nb.cells[0].source
    assert notes.startswith("**Notes from the kit")
    assert "&lt;img src=x" in notes and "\\[click\\]" in notes


# --------------------------------------------------------------------------- the parent's budget


def test_the_parent_budget_stops_cpu_and_memory_and_is_restored():
    from autograder.classroom.task import BudgetExceeded, parent_budget

    limit = resource.getrlimit(resource.RLIMIT_AS)
    with pytest.raises(BudgetExceeded):
        with parent_budget(cpu_seconds=0.2, memory_bytes=1 << 30):
            while True:
                sum(range(1000))
    with pytest.raises(MemoryError):
        with parent_budget(cpu_seconds=30, memory_bytes=256 << 20):
            bytearray(1 << 30)
    assert resource.getrlimit(resource.RLIMIT_AS) == limit
    assert len(bytearray(300 << 20)) == 300 << 20


def test_a_submission_over_the_parent_budget_scores_zero_with_the_reason(monkeypatch):
    from autograder.classroom import task as task_module

    monkeypatch.setattr(task_module, "PARENT_CPU_SECONDS", 0.001)
    content = nbformat.writes(_correct_notebook("clipping")).encode()
    outcome = task_module.run_task(task_module.GradeTask("s", "clipping", "clipping.ipynb",
                                                         content, figures=True))
    assert outcome.failure is None
    result = result_from_json(outcome.result_json)
    assert result.score == 0 and "CPU time" in " ".join(result.notes), result.notes


# --------------------------------------------------------------------------- kill -9


def _descendants(pid: int) -> set[int]:
    children: dict[int, list[int]] = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as handle:
                parent = int(handle.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        children.setdefault(parent, []).append(int(entry))
    found, todo = set(), [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            if child not in found:
                found.add(child)
                todo.append(child)
    return found


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as handle:
            return handle.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.slow
def test_kill_9_of_grade_class_leaves_no_worker_alive(tmp_path):
    root = make_class.build_course(tmp_path / "course", ("clipping",))
    hang = "import time\n\ndef outcode(point, window):\n    time.sleep(30)\n"
    for index in range(6):
        folder = root / "submitted" / f"s{index}" / "clipping"
        folder.mkdir(parents=True)
        nbformat.write(corpus.as_notebook(hang), str(folder / "clipping.ipynb"))
    process = subprocess.Popen([sys.executable, "-m", "autograder", "grade-class", str(root),
                                "--workers", "2", "--no-feedback"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               start_new_session=True)
    deadline = time.monotonic() + 120
    workers: set[int] = set()
    while time.monotonic() < deadline and len(workers) < 4:
        time.sleep(0.5)
        workers = _descendants(process.pid)
    assert len(workers) >= 2, "grade-class did not start its workers"
    time.sleep(2)
    workers = _descendants(process.pid)
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and any(_alive(pid) for pid in workers):
        time.sleep(0.2)
    left = sorted(pid for pid in workers if _alive(pid))
    for pid in left:   # never leave them behind, whatever the test's outcome
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    assert not left, left
    shutil.rmtree(tmp_path, ignore_errors=True)
