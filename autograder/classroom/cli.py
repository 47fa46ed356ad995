"""``python -m autograder grade-class COURSE_DIR``: grade a whole nbgrader course directory.

For every ``submitted/<student>/<assignment>/<assignment>.ipynb`` the kit's confined grader runs
(on local cores, or on a Dask cluster with ``--scheduler``); each result goes into nbgrader's
gradebook and ``autograded/`` folder (so formgrader, ``nbgrader generate_feedback`` and
``nbgrader export`` show it), into a feedback page with pictures, and into the resume journal.
Then the class reports are written and the summary table printed. A run that is stopped, even by
``SIGKILL``, resumes where it stopped when started again.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

from .. import ASSIGNMENTS
from ..imports import without_iri_grammars
from . import autograded
from .discover import (Submission, course_order, discover, gradebook_assignments,
                       refused_students)
from .batch import Batch
from .gradebook import autograde_creates_students, late_penalties, open_gradebook
from .journal import Journal
from .layout import CourseLayout, load_layout
from .progress import Progress
from .reports import Row, write_class_reports, write_feedback_page
from . import sections
from ..libraries import course_policies, policy_for
from .runner import LocalPool, default_workers, run_dask
from .task import GradeTask, TaskOutcome
from ..student.report import result_from_json, result_to_json
from ..text import printable


def late_note(sub: Submission) -> str:
    """The sentence a late hand-in's page opens with (nbgrader's timestamps, the due date)."""
    hours = sub.seconds_late / 3600
    when = f"{hours:.1f} hours" if hours >= 1 else f"{sub.seconds_late / 60:.0f} minutes"
    return f"Handed in {when} after the due date ({sub.duedate:%Y-%m-%d %H:%M} UTC)."


class UsageError(Exception):
    """A problem with what was asked for (exit status 2), not with a submission."""


@dataclass
class ClassRun:
    """What one ``grade-class`` run did.

    Attributes
    ----------
    layout : CourseLayout
    rows : list of Row
        Every (student, assignment) in scope, graded now or earlier.
    graded : list of (student, assignment)
        What this run graded (the rest came from the journal).
    reports : dict of str to Path
        Where the class reports went.
    pages : dict of (student, assignment) to Path
        The feedback pages written by this run.
    phases : dict of str to float
        Seconds spent per phase, for the benchmark's profile: in the workers, summed over
        submissions (``grade``, ``pictures``), and in this process (``autograded``, ``pages``,
        ``gradebook``, ``journal``, ``reports``).
    refused : list of str
        One line per student folder or gradebook id that was not graded because it cannot be a
        student's folder of the course (a symbolic link, a name that is not one printable UTF-8
        path component), and why.
    """

    layout: CourseLayout
    rows: list[Row] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)
    graded: list[tuple[str, str]] = field(default_factory=list)
    reports: dict = field(default_factory=dict)
    pages: dict = field(default_factory=dict)
    phases: dict = field(default_factory=dict)
    changes: list = field(default_factory=list)

    def spent(self, phase: str, seconds: float) -> None:
        self.phases[phase] = self.phases.get(phase, 0.0) + seconds

    @property
    def failed(self) -> list[Row]:
        return [row for row in self.rows if row.status == "failed"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("course_dir", metavar="COURSE_DIR",
                        help="the nbgrader course directory (holds nbgrader_config.py)")
    parser.add_argument("--assignment", action="append", metavar="A",
                        help="grade only this assignment (repeatable)")
    parser.add_argument("--student", action="append", metavar="S",
                        help="grade only this student (repeatable)")
    parser.add_argument("--workers", type=int, default=None, metavar="N",
                        help="local worker processes (default: the cores available)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="run the grading on the Dask cluster at ADDRESS (tcp://host:port)")
    parser.add_argument("--seed", type=int, default=None,
                        help="seed of the hidden random cases, as for `grade --seed`")
    parser.add_argument("--no-feedback", dest="feedback", action="store_false",
                        help="skip the feedback pages and pictures (scores only)")
    parser.add_argument("--regrade", action="store_true",
                        help="grade everything again, ignoring what earlier runs recorded")
    parser.add_argument("--function", metavar="NAME", default=None,
                        help="with --regrade: grade only this function again, for the whole "
                             "class, and add a before/after table to the summary")
    parser.add_argument("--out", metavar="DIR", default=None,
                        help="where the kit's reports go (default COURSE_DIR/reports)")


def run(args: argparse.Namespace) -> int:
    try:
        outcome = grade_class(
            args.course_dir, assignments=args.assignment, students=args.student,
            workers=args.workers, scheduler=args.scheduler, seed=args.seed,
            feedback=args.feedback, regrade=args.regrade, reports=args.out,
            function=args.function)
    except (UsageError, FileNotFoundError) as error:
        print(f"grade-class: {error}", file=sys.stderr)
        return 2
    # Names and messages came from hand-ins: no control character reaches the terminal.
    print(printable(outcome.reports["summary"].read_text(encoding="utf-8")), end="")
    print(printable(where_text(outcome)))
    return 1 if outcome.failed else 0


def where_text(outcome: ClassRun) -> str:
    """Where the gradebook, the reports and the feedback are, for the end of a run."""
    layout = outcome.layout
    graded = sum(row.status in ("graded", "no-notebook") for row in outcome.rows)
    lines = [
        f"graded {len(outcome.graded)} submissions in this run, "
        f"{graded - len(set(outcome.graded))} recorded earlier",
        f"gradebook:      {layout.db_url}",
        f"autograded:     {layout.autograded}",
        f"class reports:  {outcome.reports['grades']} (and functions.csv, summary.txt)",
        f"gradescope:     {outcome.reports['gradescope']}",
    ]
    if (layout.reports / "feedback").is_dir():
        lines.append(f"feedback pages: {layout.reports / 'feedback'}/<student>/<assignment>/index.html")
    for row in outcome.failed:
        lines.append(f"FAILED {row.submission.student}/{row.submission.assignment}: "
                     f"{row.notes[-1] if row.notes else ''}")
    return "\n".join(lines)


def grade_class(
    course_dir: str | Path,
    assignments: list[str] | None = None,
    students: list[str] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    seed: int | None = None,
    feedback: bool = True,
    regrade: bool = False,
    reports: str | Path | None = None,
    stream: TextIO | None = None,
    function: str | None = None,
) -> ClassRun:
    """Grade the class in ``course_dir`` (see the module docstring); the importable API.

    Raises
    ------
    UsageError
        For an assignment the gradebook does not know (``nbgrader generate_assignment`` not run),
        a ``function`` without ``regrade`` or of no assignment, or a ``rotkit.toml`` that does
        not read.
    """
    without_iri_grammars()
    # The local workers start first: their warm-up overlaps reading the course and nbgrader's
    # import here (seconds, on a small class most of the wait).
    pool = None if scheduler else LocalPool(workers or default_workers())
    try:
        return _grade_class(course_dir, assignments, students, pool, scheduler, seed, feedback,
                            regrade, reports, stream, function)
    finally:
        if pool is not None:
            pool.close()


def _grade_class(course_dir, assignments, students, pool, scheduler, seed, feedback, regrade,
                 reports, stream, function) -> ClassRun:
    layout = load_layout(course_dir, reports)
    try:
        policies = course_policies(layout.root)
    except ValueError as error:
        raise UsageError(str(error)) from None
    if function is not None:
        owner = _assignment_of(function)
        if not regrade:
            raise UsageError("--function regrades one function: give --regrade too")
        if assignments and list(assignments) != [owner]:
            raise UsageError(f"{function} is a function of {owner}, not of {', '.join(assignments)}")
        assignments = [owner]
    # An assignment is ready once `nbgrader generate_assignment` has stored its notebooks.
    known = {name: info for name, info in gradebook_assignments(layout).items() if info.notebooks}
    wanted = list(assignments) if assignments else [a for a in ASSIGNMENTS if a in known]
    for name in wanted:
        if name not in ASSIGNMENTS:
            raise UsageError(f"unknown assignment {name!r}; the kit grades {', '.join(ASSIGNMENTS)}")
        if name not in known:
            raise UsageError(f"assignment {name!r} is not in the gradebook {layout.db_url}; "
                             f"run `nbgrader generate_assignment {name}` in {layout.root} first")
    if not wanted:
        raise UsageError(f"the gradebook {layout.db_url} holds none of the kit's assignments; "
                         "run `nbgrader generate_assignment` first")
    submissions = discover(layout, {a: known[a] for a in wanted}, students)
    # The class reports cover the whole class: what this run does not grade comes from earlier
    # runs, so grading one student does not shrink grades.csv to one line.
    in_scope = {(s.student, s.assignment) for s in submissions}
    others = [s for s in discover(layout, {a: known[a] for a in ASSIGNMENTS if a in known})
              if (s.student, s.assignment) not in in_scope] if (assignments or students) else []
    run_id = f"{time.strftime('%Y%m%dT%H%M%S')}-{os.getpid()}"
    outcome = ClassRun(layout, refused=refused_students(layout, students))
    with Journal(layout.journal, run_id) as journal, \
            open_gradebook(layout.db_url, layout.course_id) as gb, \
            Batch(gb, journal) as batch:
        writer = _Writer(layout, gb, journal, feedback, seed, outcome, batch)
        writer.policies, writer.only = policies, function
        writer.penalties = late_penalties(layout.root)
        writer.creates_students = autograde_creates_students(layout.root)
        todo = writer.plan(submissions, regrade)
        writer.recorded(others)
        progress = Progress(len(todo), stream)
        tasks = (writer.task(sub) for sub in todo)
        results: Iterator[TaskOutcome]
        if scheduler:
            results = run_dask(tasks, scheduler)
        else:
            results = pool.run(tasks)
        try:
            for result in results:
                progress.step(writer.finish(result))
            writer.commit()
        finally:
            progress.close()
    outcome.rows.sort(key=lambda r: (r.submission.student, course_order(r.submission.assignment)))
    started = time.monotonic()
    outcome.reports = write_class_reports(outcome.rows, layout.reports, outcome.refused)
    sections.append(outcome.reports["summary"], sections.libraries_section(outcome.rows))
    if function is not None:
        sections.append(outcome.reports["summary"],
                        sections.regrade_section(function, outcome.changes))
    outcome.spent("reports", time.monotonic() - started)
    return outcome


def _assignment_of(function: str) -> str:
    """The assignment whose graded function (or concept) ``function`` is."""
    from .. import specs

    for assignment in ASSIGNMENTS:
        spec = specs.load(assignment)
        if function in spec.points or function in {c.name for c in spec.concepts}:
            return assignment
    raise UsageError(f"no assignment has a graded function {function!r}")


class _Writer:
    """Turns outcomes into gradebook rows, autograded notebooks, pages and journal entries."""

    #: Set by :func:`grade_class`: library policies, the one function of a regrade, the late
    #: plugin, and whether nbgrader would add a student the gradebook does not know.
    policies: dict = {}
    only: str | None = None
    penalties = None
    creates_students: bool = True

    def __init__(self, layout, gb, journal, feedback, seed, outcome: ClassRun, batch: Batch):
        self.layout, self.gb, self.journal, self.batch = layout, gb, journal, batch
        self.feedback, self.seed, self.outcome = feedback, seed, outcome
        #: (student, assignment) -> (submission, the bytes sent to the worker, or None when the
        #: hand-in was refused unread)
        self.pending: dict[tuple[str, str], tuple[Submission, bytes | None]] = {}
        self._cells: dict[str, dict] = {}

    def cells(self, assignment: str) -> dict:
        if assignment not in self._cells:
            self._cells[assignment] = autograded.source_cells(self.gb, assignment, assignment)
        return self._cells[assignment]

    def plan(self, submissions: list[Submission], regrade: bool) -> list[Submission]:
        """Sort submissions into done (from the journal), missing, no-notebook and to grade."""
        done = {} if regrade else self.journal.done()
        in_gradebook = {(s.student.id, a.name) for a in self.gb.assignments for s in a.submissions}
        known_students = {s.id for s in self.gb.students}
        #: (student, assignment) -> the earlier result a one-function regrade starts from
        self.earlier: dict = {}
        recorded = self.journal.done() if self.only else {}
        todo = []
        for sub in submissions:
            key = (sub.student, sub.assignment)
            if not sub.handed_in:
                self.outcome.rows.append(Row(sub, "missing", notes=["nothing handed in"]))
                continue
            if not self.creates_students and sub.student not in known_students:
                # `nbgrader autograde` with Autograde.create_student = False refuses the same.
                self.outcome.rows.append(Row(sub, "failed", None, [
                    f"No student with ID '{sub.student}' exists in the database "
                    "(Autograde.create_student is False)"]))
                continue
            # Read once here, as a regular file inside the course and at most the size cap, for
            # the digest; the bytes are not kept (the task reads them again when it is sent).
            content, refused = sub.read()
            digest = sub.digest(self.seed, content) if content is not None else sub.digest(
                self.seed)
            if key in done and done[key][0] == digest and key in in_gradebook:
                self.outcome.rows.append(self._journal_row(sub))
                continue
            if content is None and refused is None:
                self._no_notebook(sub, digest)
                continue
            if self.only and key in recorded and recorded[key][0] == digest:
                text = self.journal.result_json(*key)
                if text not in (None, "null"):
                    self.earlier[key] = result_from_json(text)
            todo.append(sub)
        return todo

    def recorded(self, submissions: list[Submission]) -> None:
        """Rows for submissions outside this run's scope, as earlier runs graded them (those
        never graded, or changed since, are left out)."""
        done = self.journal.done()
        for sub in submissions:
            key = (sub.student, sub.assignment)
            if not sub.handed_in:
                self.outcome.rows.append(Row(sub, "missing", notes=["nothing handed in"]))
            elif key in done and done[key][0] == sub.digest(self.seed):
                self.outcome.rows.append(self._journal_row(sub))

    def _journal_row(self, sub: Submission) -> Row:
        """The row of a submission an earlier run graded, from its journal entry: as that run
        wrote it, the note of a folder without the notebook included."""
        text = self.journal.result_json(sub.student, sub.assignment)
        if text == "null":
            return Row(sub, "no-notebook", None, list(sub.notes) + [_no_notebook_note(sub)])
        return Row(sub, "graded", result_from_json(text), list(sub.notes))

    def task(self, sub: Submission) -> GradeTask:
        content, refused = sub.read()
        if content is None and refused is None:
            refused = "the notebook was removed while the class was being graded"
        self.pending[(sub.student, sub.assignment)] = sub, content
        key = (sub.student, sub.assignment)
        return GradeTask(sub.student, sub.assignment, sub.notebook.name, content or b"",
                         self.seed, self.feedback, refused=refused,
                         libraries=policy_for(self.policies, sub.assignment),
                         only=self.only if key in getattr(self, "earlier", {}) else None)

    def _no_notebook(self, sub: Submission, digest: str) -> None:
        """A folder without the notebook: every cell scores 0, as nbgrader does."""
        self._stage(sub, None, digest, "null")
        self.outcome.graded.append((sub.student, sub.assignment))
        self.outcome.rows.append(Row(sub, "no-notebook", None,
                                     list(sub.notes) + [_no_notebook_note(sub)]))

    def _lap(self, phase: str, since: float) -> float:
        now = time.monotonic()
        self.outcome.spent(phase, now - since)
        return now

    def _stage(self, sub: Submission, result, digest: str, result_json: str,
               unchanged: frozenset = frozenset()) -> None:
        """Into the gradebook's open transaction, and into the journal once it commits (the
        gradebook first: the journal never runs ahead of it)."""
        started, journal = time.monotonic(), self.batch.journal_seconds
        self.batch.add(sub.student, sub.assignment, result, sub.timestamp, digest, result_json,
                       unchanged, penalties=self.penalties)
        self._spent_writing(started, journal)

    def commit(self) -> None:
        """Commit what is staged (the end of the run)."""
        started, journal = time.monotonic(), self.batch.journal_seconds
        self.batch.commit()
        self._spent_writing(started, journal)

    def _spent_writing(self, started: float, journal: float) -> None:
        journal = self.batch.journal_seconds - journal
        self.outcome.spent("gradebook", time.monotonic() - started - journal)
        self.outcome.spent("journal", journal)

    def finish(self, done: TaskOutcome) -> str:
        """Record one outcome; returns the progress line's label."""
        sub, content = self.pending.pop(done.key)
        label = f"{sub.student}/{sub.assignment}"
        if done.result_json is None:
            why = printable((done.failure or "unknown failure").strip().splitlines()[-1][:300],
                            one_line=True)
            self.outcome.rows.append(Row(sub, "failed", None, [f"the grader failed: {why}"]))
            return f"{label} FAILED ({why})"
        for phase, seconds in done.phases.items():
            self.outcome.spent(phase, seconds)
        clock = time.monotonic()
        result = result_from_json(done.result_json)
        if self.only:
            result = self._merged(done.key, result)
        nb, unchanged = autograded.build(content, self.layout.release / sub.assignment /
                                         sub.notebook.name, self.cells(sub.assignment), result)
        autograded.write(nb, self.layout.autograded_dir(sub.student, sub.assignment) /
                         sub.notebook.name, sub.timestamp_text)
        clock = self._lap("autograded", clock)
        if self.feedback:
            page = write_feedback_page(result, self.layout.feedback_page_dir(
                sub.student, sub.assignment), done.figures, sub.student,
                list(sub.notes) + ([late_note(sub)] if sub.late else []))
            self.outcome.pages[done.key] = page
            clock = self._lap("pages", clock)
        self._stage(sub, result, sub.digest(self.seed, content),
                    result_to_json(result) if self.only else done.result_json, unchanged)
        self.outcome.graded.append(done.key)
        self.outcome.rows.append(Row(sub, "graded", result, list(sub.notes)))
        late = " late" if sub.late else ""
        return f"{label} {result.score:g}/{result.max_score:g}{late} ({done.seconds:.1f} s)"

    def _merged(self, key, result):
        """A one-function regrade's result put into the earlier result (the other functions and
        notes as they were); records the function's score before and after."""
        from dataclasses import replace

        earlier = self.earlier.get(key)
        new = next((f for f in result.functions if f.function == self.only), None)
        before = None
        if earlier is not None and new is not None:
            old = next((f for f in earlier.functions if f.function == self.only), None)
            before = None if old is None else old.score
            # The earlier notes about this function (its library use) give way to the new ones.
            notes = [n for n in earlier.notes if not n.startswith(f"{self.only} ")]
            notes += [n for n in result.notes if n.startswith(f"{self.only} ")]
            result = replace(earlier, notes=notes, functions=[
                new if f.function == self.only else f for f in earlier.functions])
        after = next((f for f in result.functions if f.function == self.only), None)
        if after is not None:
            self.outcome.changes.append(sections.Change(
                key[0], key[1], self.only, before, after.score, after.points))
        return result


def _no_notebook_note(sub: Submission) -> str:
    return f"no {sub.notebook.name} in the handed-in folder"
