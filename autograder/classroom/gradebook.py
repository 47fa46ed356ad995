"""Writing the kit's results into nbgrader's own gradebook, whole submissions per transaction.

``nbgrader autograde`` fills the gradebook in three steps (``Autograde.init_assignment`` creates
the student and the submission with its timestamp, and ``SaveAutoGrades`` sets each grade cell's
``auto_score`` and each solution cell's ``auto_comment``), committing after every cell. Here the
same rows are made with nbgrader's own ORM classes (:func:`stage_result`) and committed once for
one submission (:func:`write_result`) or for several (:mod:`.batch`), so a run killed at any
moment leaves each submission either as it was or completely written. Rows follow nbgrader's
rules: a manual score a grader gave is never overwritten (the cell is flagged for review
instead), a cell without an automatic score needs a manual grade, and a missing notebook scores 0.

Which kit result fills which cell: the grade cell ``test_<function>`` takes the score of
``<function>``, a concept question's cell the score of its variable, scaled to the cell's points
(they are equal in the kit's course, where the points come from the cases).
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime

from ..student.report import AssignmentResult

#: The auto comment nbgrader puts on a solution cell the student left as released.
NO_RESPONSE = "No response."


@dataclass(frozen=True)
class Written:
    """What went into the gradebook for one submission (for the reports and the tests)."""

    student: str
    assignment: str
    scores: dict  # grade cell name -> auto score (None where a person must grade)


def function_for_cell(cell_name: str, functions: set[str]) -> str | None:
    """The graded function (or concept variable) whose score a grade cell takes, if any.

    >>> function_for_cell("test_clip_line", {"clip_line", "outcode"})
    'clip_line'
    >>> function_for_cell("test_GIMBAL_LOCK_AXES", {"GIMBAL_LOCK_AXES"})
    'GIMBAL_LOCK_AXES'
    >>> function_for_cell("written_answer", {"clip_line"}) is None
    True
    """
    candidates = [cell_name]
    for prefix in ("test_", "concept_"):
        if cell_name.startswith(prefix):
            candidates.append(cell_name[len(prefix):])
    by_lower = {name.lower(): name for name in functions}
    for candidate in candidates:
        if candidate in functions:
            return candidate
        if candidate.lower() in by_lower:
            return by_lower[candidate.lower()]
    return None


def open_gradebook(db_url: str, course_id: str):
    """nbgrader's :class:`~nbgrader.api.Gradebook` on the course's database."""
    from nbgrader.api import Gradebook

    return Gradebook(db_url, course_id)


def _submission_rows(gb, assignment: str, student: str):
    """The student's submission of ``assignment``, made (uncommitted) as ``add_submission``
    makes it when missing: a grade per grade cell, a comment per solution cell; and whether it
    was made now."""
    from nbgrader.api import (Comment, Grade, MissingEntry, Student, SubmittedAssignment,
                              SubmittedNotebook)

    try:
        student_row = gb.find_student(student)
    except MissingEntry:
        student_row = Student(id=student)
        gb.db.add(student_row)
    try:
        return gb.find_submission(assignment, student), False
    except MissingEntry:
        pass
    with gb.db.no_autoflush:
        submission = SubmittedAssignment(assignment=gb.find_assignment(assignment),
                                         student=student_row)
        for notebook in submission.assignment.notebooks:
            submitted = SubmittedNotebook(notebook=notebook, assignment=submission)
            for cell in notebook.grade_cells:
                Grade(cell=cell, notebook=submitted)
            for cell in notebook.solution_cells:
                Comment(cell=cell, notebook=submitted)
            for cell in notebook.task_cells:
                Comment(cell=cell, notebook=submitted)
                Grade(cell=cell, notebook=submitted)
        gb.db.add(submission)
    gb.db.flush()
    return submission, True


def course_config(root):
    """The course's ``nbgrader_config.py`` as nbgrader's traitlets ``Config`` (empty without it)."""
    from pathlib import Path

    from traitlets.config import Config
    from traitlets.config.loader import PyFileConfigLoader

    if (Path(root) / "nbgrader_config.py").is_file():
        return PyFileConfigLoader("nbgrader_config.py", path=str(root)).load_config()
    return Config()


def autograde_creates_students(root) -> bool:
    """``Autograde.create_student`` of the course: whether ``nbgrader autograde`` adds a student
    the gradebook does not know (True by default) or refuses the submission."""
    from nbgrader.converters.autograde import Autograde

    section = course_config(root).get("Autograde", {})
    if "create_student" in section:
        return bool(section["create_student"])
    return bool(Autograde.class_traits()["create_student"].default_value)


def late_penalties(root):
    """nbgrader's ``AssignLatePenalties`` preprocessor as the course configures it.

    It is made from the course's ``nbgrader_config.py`` exactly as ``nbgrader autograde`` makes
    it (``c.AssignLatePenalties.plugin_class`` names the plugin, ``c.LateSubmissionPlugin``
    configures the stock one), with its plugin instantiated, so :func:`write_result` can ask the
    same plugin for the same penalty. A plugin class given by name is imported with the course
    directory on ``sys.path``, as it is when nbgrader runs there.
    """
    import sys
    from pathlib import Path

    from nbgrader.preprocessors import AssignLatePenalties

    root = str(Path(root).resolve())
    added = root not in sys.path
    if added:
        sys.path.insert(0, root)
    try:
        config = course_config(root)
        preprocessor = AssignLatePenalties(config=config)
        preprocessor.init_plugin()
    finally:
        if added:
            sys.path.remove(root)
    return preprocessor


def _assign_late_penalties(gb, student: str, assignment: str, penalties) -> None:
    """Each notebook's ``late_submission_penalty``, as ``AssignLatePenalties.preprocess`` sets
    it: reset to ``None``, then, for a late submission, the plugin's penalty on the notebook's
    score, kept between 0 and that score. Needs the scores flushed (the score is a query)."""
    gb.db.flush()
    submission = gb.find_submission(assignment, student)
    seconds_late = submission.total_seconds_late
    for notebook in submission.notebooks:
        gb.db.expire(notebook)   # the score column reads the grades just flushed
        notebook.late_submission_penalty = None
        if seconds_late > 0:
            penalty = penalties.plugin_inst.late_submission_penalty(
                student, notebook.score, seconds_late)
            if penalty is not None:
                notebook.late_submission_penalty = penalties._check_late_penalty(notebook,
                                                                                 penalty)


def write_result(
    gb,
    student: str,
    assignment: str,
    result: AssignmentResult | None,
    timestamp: datetime | None,
    unchanged_cells: frozenset[str] = frozenset(),
    penalties=None,
) -> Written:
    """Record one graded submission in the gradebook, in one transaction.

    Parameters
    ----------
    gb : nbgrader.api.Gradebook
    student, assignment : str
    result : AssignmentResult or None
        The kit's result; ``None`` when no notebook was handed in (every cell scores 0, as
        ``nbgrader autograde`` does for a missing notebook).
    timestamp : datetime or None
        The hand-in time (naive UTC); the gradebook derives lateness from it and the due date.
    unchanged_cells : frozenset of str
        Solution cells the student left exactly as released (they get "No response.").
    penalties : nbgrader.preprocessors.AssignLatePenalties, optional
        The course's late-submission plugin (:func:`late_penalties`); without it, no penalty
        is set.

    Returns
    -------
    Written
    """
    try:
        written = stage_result(gb, student, assignment, result, timestamp, unchanged_cells,
                               penalties)
        gb.db.commit()
    except BaseException:
        gb.db.rollback()
        raise
    return written


def stage_result(
    gb,
    student: str,
    assignment: str,
    result: AssignmentResult | None,
    timestamp: datetime | None,
    unchanged_cells: frozenset[str] = frozenset(),
    penalties=None,
) -> Written:
    """Make one submission's rows as :func:`write_result` does, flushed but not committed.

    The caller commits (or rolls back) the session's transaction: several submissions staged
    one after another go in with one commit (:class:`autograder.classroom.batch.Batch`). If this
    raises, the transaction holds part of the submission and must be rolled back.

    Parameters and return value are those of :func:`write_result`.
    """
    # Reading a row must not flush the half-written ones: one flush, at the end.
    with gb.db.no_autoflush:
        scores, submission, made_now = _fill(gb, student, assignment, result, timestamp,
                                             unchanged_cells)
    # A submission made now starts without penalties; on time, it keeps none (the plugin is
    # only asked about late ones), so the queries for its lateness and scores are not needed.
    if penalties is not None and not (made_now and _on_time(submission, timestamp)):
        _assign_late_penalties(gb, student, assignment, penalties)
    gb.db.flush()
    return Written(student, assignment, scores)


def _on_time(submission, timestamp: datetime | None) -> bool:
    """Whether a submission without an extension handed in at ``timestamp`` is on time: no
    timestamp, no due date, or not after it (nbgrader's ``total_seconds_late`` is then 0)."""
    duedate = submission.assignment.duedate
    return timestamp is None or duedate is None or timestamp <= duedate


def _fill(gb, student, assignment, result, timestamp, unchanged_cells):
    """Set the submission's rows (made if missing); returns grade cell -> auto score, the
    submission, and whether it was made now."""
    submission, made_now = _submission_rows(gb, assignment, student)
    submission.timestamp = timestamp
    scores = {}
    by_function = {f.function: f for f in result.functions} if result is not None else {}
    for notebook in submission.notebooks:
        graded_here = notebook.name == assignment
        for grade in notebook.grades:
            if result is None:
                auto = 0.0
            elif not graded_here:
                auto = None
            else:
                function = function_for_cell(grade.name, set(by_function))
                auto = None if function is None else _scaled(by_function[function], grade)
            grade.auto_score = auto
            grade.needs_manual_grade = grade.manual_score is not None or auto is None
            scores[grade.name] = auto
        for comment in notebook.comments:
            left_blank = result is None or comment.name in unchanged_cells
            comment.auto_comment = NO_RESPONSE if graded_here and left_blank else None
    return scores, submission, made_now


def _scaled(function_result, grade) -> float:
    """The function's score in the cell's points (equal in the kit's own course).

    Full credit is the cell's points exactly: rounding ``cell × score / points`` to 10 digits
    would give a cell of 0.8181818181818182 points 0.8181818182, which is not full marks.
    """
    # The grade cell's own column: ``Grade.max_score`` is a query per read.
    cell_points = float(grade.cell.max_score)
    if function_result.points <= 0:
        return 0.0
    if function_result.full_credit:
        return cell_points
    return min(cell_points, round(cell_points * function_result.score / function_result.points,
                                  10))


def read_scores(db_url: str, course_id: str) -> dict[tuple[str, str], dict[str, float | None]]:
    """Every (student, assignment) -> grade cell -> score (manual over automatic), as nbgrader
    reports them; for the tests and the benchmark's comparison."""
    from nbgrader.api import Gradebook

    out: dict = {}
    with Gradebook(db_url, course_id) as gb:
        for assignment in gb.assignments:
            for submission in assignment.submissions:
                cells = out.setdefault((submission.student.id, assignment.name), {})
                for notebook in submission.notebooks:
                    for grade in notebook.grades:
                        cells[grade.name] = grade.score
    return out
