"""Which submissions a course directory holds, when they were handed in, and which are late.

nbgrader's ``collect`` (or an instructor copying files by hand) leaves
``submitted/<student>/<assignment>/<assignment>.ipynb`` and a ``timestamp.txt`` next to it. The
assignments, their due dates and the known students come from nbgrader's gradebook, which
``nbgrader generate_assignment`` (and ``nbgrader db``) fill in. A student who handed in nothing for
an assignment still gets a row, so the class report shows the gap.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from .. import ASSIGNMENTS
from .layout import CourseLayout

#: nbgrader's name for the hand-in time written by ``nbgrader submit``/``collect``.
TIMESTAMP_FILE = "timestamp.txt"


@dataclass(frozen=True)
class AssignmentInfo:
    """One assignment as the gradebook knows it.

    Attributes
    ----------
    name : str
    duedate : datetime or None
        Naive UTC, as nbgrader stores it.
    notebooks : tuple of str
        The notebook names (without ``.ipynb``) of the assignment.
    """

    name: str
    duedate: datetime | None
    notebooks: tuple[str, ...]


@dataclass(frozen=True)
class Submission:
    """One student's hand-in (or its absence) for one assignment.

    Attributes
    ----------
    student, assignment : str
    directory : Path
        ``submitted/<student>/<assignment>``; may not exist.
    notebook : Path
        The graded notebook, ``<directory>/<assignment>.ipynb``; may not exist.
    timestamp : datetime or None
        Naive UTC, parsed by nbgrader from ``timestamp.txt``.
    duedate : datetime or None
    notes : tuple of str
        Problems with the hand-in itself (an unreadable timestamp).
    """

    student: str
    assignment: str
    directory: Path
    notebook: Path
    timestamp: datetime | None
    duedate: datetime | None
    notes: tuple[str, ...] = field(default=())

    @property
    def handed_in(self) -> bool:
        """Whether the student's assignment folder exists at all."""
        return self.directory.is_dir()

    @property
    def seconds_late(self) -> float:
        """Seconds after the due date (0 when on time, undated or without a due date)."""
        if self.timestamp is None or self.duedate is None:
            return 0.0
        return max(0.0, (self.timestamp - self.duedate).total_seconds())

    @property
    def late(self) -> bool:
        return self.seconds_late > 0

    def digest(self, seed: int | None = None, content: bytes | None = None) -> str:
        """A fingerprint of what grading this submission depends on: the notebook's bytes
        (or its absence), the assignment and the seed. An unchanged digest means an unchanged
        result, so a resumed run may skip it. ``content`` is the notebook's bytes if already
        read."""
        sha = hashlib.sha256(f"{self.assignment}\0{seed}\0".encode())
        if content is not None:
            sha.update(content)
        elif self.notebook.is_file():
            sha.update(self.notebook.read_bytes())
        else:
            sha.update(b"\0missing")
        return sha.hexdigest()


def course_order(assignment: str) -> tuple[int, str]:
    """Sort key: the kit's assignments in course order, any others after them by name."""
    if assignment in ASSIGNMENTS:
        return ASSIGNMENTS.index(assignment), assignment
    return len(ASSIGNMENTS), assignment


def read_timestamp(directory: Path) -> tuple[datetime | None, str | None]:
    """The hand-in time from ``directory/timestamp.txt`` as nbgrader parses it.

    Returns
    -------
    (timestamp, note)
        ``timestamp`` is naive UTC or ``None``; ``note`` says why a present file was unusable.
    """
    from nbgrader.utils import parse_utc

    path = directory / TIMESTAMP_FILE
    if not path.is_file():
        return None, None
    text = path.read_text(errors="replace").strip()
    if not text:
        return None, f"{TIMESTAMP_FILE} is empty; the submission is treated as on time"
    try:
        return parse_utc(text).replace(tzinfo=None), None
    except (ValueError, OverflowError):
        return None, f"{TIMESTAMP_FILE} is unreadable ({text[:40]!r}); treated as on time"


def gradebook_assignments(layout: CourseLayout) -> dict[str, AssignmentInfo]:
    """The assignments in the course's gradebook, by name."""
    from nbgrader.api import Gradebook

    with Gradebook(layout.db_url, layout.course_id) as gb:
        return {
            a.name: AssignmentInfo(a.name, a.duedate, tuple(nb.name for nb in a.notebooks))
            for a in gb.assignments
        }


def gradebook_students(layout: CourseLayout) -> list[str]:
    from nbgrader.api import Gradebook

    with Gradebook(layout.db_url, layout.course_id) as gb:
        return [s.id for s in gb.students]


def discover(
    layout: CourseLayout,
    assignments: dict[str, AssignmentInfo],
    only_students: list[str] | None = None,
) -> list[Submission]:
    """Every (student, assignment) pair of the class, in a stable order.

    The class is every student with a folder in ``submitted/`` plus every student in the
    gradebook; ``only_students`` narrows it (an unknown name still gets a row, reported missing).
    """
    students = set(gradebook_students(layout))
    if layout.submitted.is_dir():
        students.update(p.name for p in layout.submitted.iterdir()
                        if p.is_dir() and not p.name.startswith("."))
    if only_students:
        students = set(only_students)
    found = []
    for student in sorted(students):
        for name in sorted(assignments, key=course_order):
            info = assignments[name]
            directory = layout.submission_dir(student, name)
            timestamp, note = read_timestamp(directory)
            found.append(Submission(
                student=student,
                assignment=name,
                directory=directory,
                notebook=directory / f"{name}.ipynb",
                timestamp=timestamp,
                duedate=info.duedate,
                notes=(note,) if note else (),
            ))
    return found
