"""Where things live in an nbgrader course directory, as nbgrader itself reads them.

The course's ``nbgrader_config.py`` may rename the step folders or point the gradebook at
another database, so the paths come from nbgrader's own :class:`~nbgrader.coursedir.CourseDirectory`
configured from that file, not from hard-coded names. The kit's own outputs (class CSVs, the
Gradescope-style results, the feedback pages with pictures and the resume journal) go into one
folder of their own, ``reports/`` by default, which no nbgrader command touches.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

#: The kit's output folder inside the course directory, unless ``--out`` says otherwise.
REPORTS = "reports"


@dataclass(frozen=True)
class CourseLayout:
    """The folders and the gradebook of one course directory.

    Attributes
    ----------
    root : Path
        The course directory (holds ``nbgrader_config.py``).
    source, release, submitted, autograded, feedback : Path
        nbgrader's step folders.
    db_url : str
        SQLAlchemy URL of nbgrader's gradebook, ``sqlite:///<root>/gradebook.db`` by default.
    course_id : str
        nbgrader's ``CourseDirectory.course_id`` ("" unless configured).
    reports : Path
        The kit's outputs.
    """

    root: Path
    source: Path
    release: Path
    submitted: Path
    autograded: Path
    feedback: Path
    db_url: str
    course_id: str
    reports: Path

    @property
    def journal(self) -> Path:
        """The resume journal (SQLite, WAL mode)."""
        return self.reports / "journal.sqlite"

    def submission_dir(self, student: str, assignment: str) -> Path:
        return self.submitted / student / assignment

    def autograded_dir(self, student: str, assignment: str) -> Path:
        return self.autograded / student / assignment

    def feedback_page_dir(self, student: str, assignment: str) -> Path:
        """Where the kit's feedback page and pictures for one submission go."""
        return self.reports / "feedback" / student / assignment


def load_layout(root: str | Path, reports: str | Path | None = None) -> CourseLayout:
    """Read the course directory's layout from its ``nbgrader_config.py``.

    Parameters
    ----------
    root : path
        The course directory.
    reports : path, optional
        The kit's output folder (default ``<root>/reports``).

    Raises
    ------
    FileNotFoundError
        When ``root`` is not a directory.
    """
    from nbgrader.coursedir import CourseDirectory
    from traitlets.config import Config
    from traitlets.config.loader import PyFileConfigLoader

    root = Path(root).resolve()
    if not root.is_dir():
        raise FileNotFoundError(f"no course directory at {root}")
    config = Config()
    if (root / "nbgrader_config.py").is_file():
        config = PyFileConfigLoader("nbgrader_config.py", path=str(root)).load_config()
    coursedir = CourseDirectory(config=config, root=str(root))

    def step(name: str) -> Path:
        return root / getattr(coursedir, f"{name}_directory")

    return CourseLayout(
        root=root,
        source=step("source"),
        release=step("release"),
        submitted=step("submitted"),
        autograded=step("autograded"),
        feedback=step("feedback"),
        db_url=coursedir.db_url,
        course_id=coursedir.course_id,
        reports=Path(reports).resolve() if reports else root / REPORTS,
    )
