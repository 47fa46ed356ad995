"""Does the student-side ``check`` judge, diagnose and show the visible cases the grader's way?

And do the hints escalate? Both run in the student's kernel; these tests call them directly (text
output) and once through a real Jupyter kernel (HTML output).
"""

import re
import textwrap

import numpy as np
import pytest

import solutions
from autograder import ASSIGNMENTS, specs
from autograder.misconceptions import checked_by
from autograder.student import check, checking, hint, hints
from autograder.student.case import Case
from autograder.student.checking import VISIBLE_ONLY, run_visible
from autograder.student.explain import explain
from autograder.student.judge import call, judge_case
from solutions import arcball, clipping, euler, slerp

ALL_FUNCTIONS = [(assignment, name) for assignment in ASSIGNMENTS
                 for name in specs.load(assignment).points]


def _reference(assignment, name):
    return getattr(getattr(solutions, assignment), name)


@pytest.mark.parametrize("assignment, name", ALL_FUNCTIONS, ids=[n for _, n in ALL_FUNCTIONS])
def test_the_reference_passes_every_visible_case(assignment, name):
    summary = check(_reference(assignment, name), show=False)
    assert summary.total > 0
    assert summary.passed == summary.total, [
        (c.case_id, c.message) for c in summary.result.cases if not c.passed]
    assert summary.diagnosis is None


# --- planted misconceptions: each a student's wrong function and the id it must be named -------

# Each planted function refuses bad input as the reference does (a student with a misconception
# still checks the arguments), as the misconception models do.

@checked_by(clipping.clip_line)
def _endpoints_swapped(p0, p1, window):
    piece = clipping.clip_line(p0, p1, window)
    return None if piece is None else (piece[1], piece[0])


@checked_by(arcball.quat_from_axis_angle)
def _full_angle(axis, angle):
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return np.append(np.sin(angle) * n, np.cos(angle))


@checked_by(euler.rotation_y)
def _degrees_ry(theta):
    return euler.rotation_y(np.radians(theta))


@checked_by(euler.rotation_y)
def _transposed_ry(theta):
    return euler.rotation_y(theta).T


def _multiply_order(q1, q2):
    return arcball.quat_multiply(q2, q1)


@checked_by(arcball.arcball_point)
def _y_not_flipped(x, y, width, height):
    return arcball.arcball_point(x, height - y, width, height)


@checked_by(arcball.arcball_quat)
def _single_arc(p0, p1):
    return arcball.rotation_between(p0, p1)


@checked_by(slerp.slerp)
def _nlerp_for_slerp(q0, q1, t):
    if np.ndim(t) == 0:
        return slerp.nlerp(q0, q1, t)
    return np.array([slerp.nlerp(q0, q1, s) for s in t])


PLANTED = {
    "clip_line-endpoints-swapped": ("clip_line", _endpoints_swapped, "endpoints-swapped"),
    "quat_from_axis_angle-full-angle": ("quat_from_axis_angle", _full_angle, "full-angle"),
    "rotation_y-degrees": ("rotation_y", _degrees_ry, "degrees"),
    "rotation_y-transposed": ("rotation_y", _transposed_ry, "inverse-rotation"),
    "quat_multiply-order": ("quat_multiply", _multiply_order, "multiply-order"),
    "arcball_point-y-not-flipped": ("arcball_point", _y_not_flipped, "y-not-flipped"),
    "arcball_quat-single-arc": ("arcball_quat", _single_arc, "single-arc"),
    "slerp-nlerp": ("slerp", _nlerp_for_slerp, "lerp-not-slerp"),
}


@pytest.mark.parametrize("name, planted, misconception", PLANTED.values(), ids=PLANTED.keys())
def test_a_planted_misconception_is_named(name, planted, misconception):
    summary = check(planted, name=name, show=False)
    assert summary.passed < summary.total
    assert summary.diagnosis == misconception
    assert summary.explanation == explain(misconception)


@pytest.mark.parametrize("name, planted, misconception", PLANTED.values(), ids=PLANTED.keys())
def test_the_shown_check_prints_the_diagnosis_sentence(name, planted, misconception, capsys):
    check(planted, name=name)
    shown = capsys.readouterr().out
    assert explain(misconception) in shown
    assert VISIBLE_ONLY in shown


# --- answers that are not answers: failed rows, never an exception -----------------------------

def _raises(*args, **kwargs):
    raise RuntimeError("not written yet")


def _not_implemented(*args, **kwargs):
    raise NotImplementedError()


def _nan_quaternion(*args, **kwargs):
    return np.full(4, np.nan)


def _wrong_shape(*args, **kwargs):
    return np.zeros(3)


def _text(*args, **kwargs):
    return "a quaternion"


def _nothing(*args, **kwargs):
    return None


BROKEN = {
    "raises": (_raises, "error"),
    "not-implemented": (_not_implemented, "error"),
    "nan": (_nan_quaternion, "fail"),
    "wrong-shape": (_wrong_shape, "fail"),
    "text": (_text, "fail"),
    "none": (_nothing, "fail"),
}


@pytest.mark.parametrize("broken, status", BROKEN.values(), ids=BROKEN.keys())
def test_a_broken_function_gives_failed_rows_not_an_exception(broken, status, capsys):
    summary = check(broken, name="quat_multiply")
    assert summary.passed == 0 and summary.total > 0
    assert {case.status for case in summary.result.cases if not case.raises} == {status}
    # A bad-input case expects ValueError: anything else fails it.
    assert {case.status for case in summary.result.cases if case.raises} <= {"fail"}
    assert all(case.message for case in summary.result.cases)
    assert "quat_multiply" in capsys.readouterr().out


def test_a_raising_function_shows_what_it_raised(capsys):
    check(_raises, name="slerp")
    assert "raised RuntimeError: not written yet" in capsys.readouterr().out


def test_a_hanging_function_times_out_instead_of_hanging():
    def outcode(point, window):
        while True:
            pass

    summary = check(outcode, time_limit=0.05, show=False)
    assert {case.status for case in summary.result.cases} == {"timeout"}


def test_a_function_that_changes_its_inputs_does_not_change_the_cases():
    def quat_conjugate(q):
        answer = arcball.quat_conjugate(q)
        np.asarray(q)[...] = 9.0 if isinstance(q, np.ndarray) else 0.0
        if isinstance(q, list):
            q[:] = [9.0] * len(q)
        return answer

    assert check(quat_conjugate, show=False).all_passed
    assert check(arcball.quat_conjugate, show=False).all_passed


def _bad_input_case():
    return Case(case_id="quat_from_axis_angle/zero-axis", function="quat_from_axis_angle",
                about="a zero axis is refused", comparison="raises", tolerance={},
                raises="ValueError", args=((0.0, 0.0, 0.0), 1.0), kwargs={}, visible=True)


def test_a_bad_input_case_passes_with_the_value_error():
    outcome = call(arcball.quat_from_axis_angle, _bad_input_case(), 1.0)
    assert outcome.status == "raised" and outcome.exception == "ValueError"
    assert judge_case(_bad_input_case(), None, outcome)[0] == "pass"


def test_a_bad_input_case_fails_without_the_value_error():
    outcome = call(_full_angle.__wrapped__, _bad_input_case(), 1.0)  # without the argument check
    assert outcome.status == "ok"
    status, _, message, _ = judge_case(_bad_input_case(), None, outcome)
    assert status == "fail" and "ValueError" in message


def test_a_raised_message_names_the_exception_once(capsys):
    def quat_from_axis_angle(axis, angle):
        raise ValueError("axis must not be zero")

    summary = check(quat_from_axis_angle, show=False)
    messages = {case.message for case in summary.result.cases if not case.raises}
    assert messages == {"raised ValueError: axis must not be zero"}


# --- the summary and the wording -------------------------------------------------------------

def test_the_summary_is_one_line_and_says_visible_only():
    from autograder.student.visible import find

    text = repr(check(clipping.clip_line, show=False))
    total = len(find("clip_line").cases)
    assert "\n" not in text
    assert f"{total}/{total} visible cases passed" in text
    assert "visible cases only" in text and "hidden cases are graded later" in text


def test_the_printed_table_says_visible_only(capsys):
    check(clipping.outcode)
    assert VISIBLE_ONLY in capsys.readouterr().out


def test_a_renamed_function_is_checked_under_the_given_name():
    def my_clipper(p0, p1, window):
        return clipping.clip_line(p0, p1, window)

    assert check(my_clipper, name="clip_line", show=False).all_passed


def test_an_unknown_name_says_how_to_name_it(capsys):
    def helper(x):
        return x

    summary = check(helper)
    assert summary.total == 0
    assert "name=" in capsys.readouterr().out


def test_a_value_that_is_not_a_function_is_refused_politely(capsys):
    summary = check(42)
    assert summary.total == 0
    assert "not a function" in capsys.readouterr().out


def test_grading_makes_check_silent(monkeypatch, capsys):
    monkeypatch.setenv("ROTKIT_GRADING", "1")
    assert check(_raises, name="clip_line") is None
    assert capsys.readouterr() == ("", "")


def test_the_result_carries_the_function_s_points_and_visible_rows():
    summary = check(clipping.clip_polygon, show=False)
    assert summary.result.points == specs.load("clipping").points["clip_polygon"]
    assert summary.result.picture == specs.load("clipping").function("clip_polygon").picture
    assert summary.result.full_credit
    assert all(case.visible for case in summary.result.cases)


def test_the_html_shows_table_diagnosis_picture_and_warning():
    result, answers = run_visible(_endpoints_swapped, "clip_line")
    from autograder.student.visible import find

    cases_by_id = {case.case_id: case for case in find("clip_line").cases}
    page = checking._html(result, answers, cases_by_id)
    assert '<table class="rotkit-table"' in page
    assert 'data-diagnosis="endpoints-swapped"' in page
    assert '<img class="rotkit-picture"' in page and "data:image/png;base64," in page
    assert "hidden cases are graded later" in page


@pytest.mark.slow
def test_in_a_jupyter_kernel_check_shows_html_with_the_picture(tmp_path):
    nbformat = pytest.importorskip("nbformat")
    from nbclient import NotebookClient

    source = textwrap.dedent("""
        from autograder.student import check
        def clip_line(p0, p1, window):
            from solutions.clipping import clip_line as reference
            piece = reference(p0, p1, window)
            return None if piece is None else (piece[1], piece[0])
        summary = check(clip_line)
    """)
    notebook = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(source)])
    NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
    outputs = notebook.cells[0].outputs
    pages = [o["data"]["text/html"] for o in outputs if "text/html" in o.get("data", {})]
    assert len(pages) == 1
    assert 'data-diagnosis="endpoints-swapped"' in pages[0]
    assert "data:image/png;base64," in pages[0]



@pytest.mark.slow
def test_in_a_jupyter_kernel_check_shows_its_table_once_and_its_summary_later(tmp_path):
    """``check(f)`` as a cell's last line shows the table and not the summary line again; the
    summary, asked for in a later cell, shows; a wrong answer is shown failing both ways."""
    nbformat = pytest.importorskip("nbformat")
    from nbclient import NotebookClient

    cells = ["""
        from autograder.student import check
        def clip_line(p0, p1, window):
            from solutions.clipping import clip_line as reference
            piece = reference(p0, p1, window)
            return None if piece is None else (piece[1], piece[0])
        """, "check(clip_line, picture=False)", "summary = check(clip_line, picture=False)",
             "summary"]
    notebook = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_code_cell(textwrap.dedent(c)) for c in cells])
    NotebookClient(notebook, timeout=120, kernel_name="python3").execute()
    shown = [[(o["output_type"], "text/html" in o.get("data", {}),
               o.get("data", {}).get("text/plain", "")) for o in cell.outputs]
             for cell in notebook.cells[1:]]
    table, assigned, later = shown
    assert [kind for kind, html, _ in table] == ["display_data"] and table[0][1]
    assert [kind for kind, html, _ in assigned] == ["display_data"] and assigned[0][1]
    assert len(later) == 1 and not later[0][1]
    assert "visible cases passed" in later[0][2] and "endpoints-swapped" in later[0][2]
    passed, total = map(int, re.search(r"(\d+)/(\d+) visible", later[0][2]).groups())
    assert passed < total


# --- hints ---------------------------------------------------------------------------------------

HINTED = [name for _, name in ALL_FUNCTIONS] + ["gimbal_lock_axes", "slerp_q_to_minus_q",
                                                 "squad_path", "euler_debugging"]


@pytest.mark.parametrize("name", HINTED)
def test_every_question_has_three_distinct_hint_levels(name):
    levels = [hints.hint_text(name, level) for level in (1, 2, 3)]
    assert all(len(text) > 40 for text in levels)
    assert len(set(levels)) == 3


def test_hints_escalate_one_level_per_call_and_stay_at_the_plan(capsys):
    hints.reset_hints()
    for level in (1, 2, 3, 3):
        hint("clip_line")
        shown = capsys.readouterr().out
        assert f"Hint {level} of 3 for clip_line" in shown
        assert hints.hint_text("clip_line", level) in shown


def test_a_hint_level_can_be_asked_for(capsys):
    hints.reset_hints()
    hint("slerp", level=2)
    assert hints.hint_text("slerp", 2) in capsys.readouterr().out
    hint("slerp")
    assert "Hint 3 of 3" in capsys.readouterr().out


def test_a_hint_is_found_by_the_function_itself_and_in_any_case(capsys):
    hints.reset_hints()
    hint(clipping.clip_line)
    assert "Hint 1 of 3 for clip_line" in capsys.readouterr().out
    hint("CLIP_LINE")
    assert "Hint 2 of 3 for clip_line" in capsys.readouterr().out
    hint("SLERP_Q_TO_MINUS_Q", level=1)
    assert hints.hint_text("slerp_q_to_minus_q", 1) in capsys.readouterr().out


def test_the_hints_are_the_specs_hints():
    for assignment in ASSIGNMENTS:
        for name, levels in specs.load(assignment).hints.items():
            assert tuple(hints.hint_text(name, level) for level in (1, 2, 3)) == tuple(levels)


def test_an_unknown_hint_lists_the_known_ones(capsys):
    hint("no_such_question")
    shown = capsys.readouterr().out
    assert "no hints" in shown and "clip_line" in shown


def test_grading_makes_hints_silent(monkeypatch, capsys):
    monkeypatch.setenv("ROTKIT_GRADING", "1")
    hint("clip_line")
    assert capsys.readouterr() == ("", "")


def test_the_hint_html_marks_code_and_names_the_level():
    page = hints._as_html("quat_to_matrix", 2, hints.hint_text("quat_to_matrix", 2), False)
    assert 'data-level="2"' in page and "<code>" in page and "the formula" in page


def test_hints_keep_the_kit_s_conventions():
    assert "cos(t / 2)" in hints.hint_text("quat_from_axis_angle", 2)
    assert "[x, y, z, w]" in hints.hint_text("quat_multiply", 1)
    assert "scalar" in hints.hint_text("quat_multiply", 1).lower()
    # The arcball's quaternion halves nothing (how far it turns is a question of the notebook).
    assert "No half angles" in hints.hint_text("arcball_quat", 1)
    assert "[p0 x p1, p0 . p1]" in hints.hint_text("arcball_quat", 2)


def test_a_diagnosis_links_to_its_lecture_section():
    from autograder.student.checking import run_visible, _html
    from autograder.student.visible import find

    def slerp(q0, q1, t):   # normalised lerp: the right path at the wrong speed
        q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
        q1 = -q1 if q0 @ q1 < 0 else q1
        q = np.multiply.outer(1 - np.asarray(t, float), q0) + np.multiply.outer(t, q1)
        return q / np.linalg.norm(q, axis=-1, keepdims=True)

    result, answers = run_visible(slerp, "slerp")
    assert result.diagnosis == "lerp-not-slerp"
    page = _html(result, answers, {c.case_id: c for c in find("slerp").cases})
    assert ('href="../lectures/08-interpolation.html#Slerp:-constant-speed-on-the-great-circle"'
            in page)


def test_check_reads_a_concept_answer_without_telling_whether_it_is_right():
    from autograder.student.checking import check

    readable = check({"x", "y"}, name="GIMBAL_LOCK_AXES", show=False)
    assert "reads as an answer" in readable.note and "graded with the hidden cases" in readable.note
    right = check({"y", "z"}, name="GIMBAL_LOCK_AXES", show=False)
    # The right answer and a wrong one are told the same: the answer is graded later.
    assert right.note.split(" reads as ")[1] == readable.note.split(" reads as ")[1]
    unreadable = check("y plus z", name="GIMBAL_LOCK_AXES", show=False)
    assert "could not read the answer as axis names" in unreadable.note
    assert "is not set" in check(None, name="LERP_FASTEST_AT", show=False).note
