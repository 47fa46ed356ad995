"""The parts of :mod:`autograder` that may be shown to students, and a copier for them.

The student bundle ships them, and the sandbox mounts a copy read-only so that a notebook's
``from autograder.student import check`` works while it is graded. None of them may import the
reference solutions or the hidden cases; ``tests/test_student_files.py`` scans for that.
"""

from __future__ import annotations

import shutil
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent

#: Files and folders of the package, relative to it, that students may read.
STUDENT_SAFE = (
    "__init__.py",
    "compare.py",
    "diagnose.py",
    "explain.py",
    "plots.py",
    "report.py",
    "student",
)


def copy_student_package(dest: Path) -> Path:
    """Copy the student-safe modules into ``dest/autograder`` and return that folder.

    Parameters
    ----------
    dest : Path
        A folder to put the package in; created if missing. An existing ``dest/autograder`` is
        replaced.

    Returns
    -------
    Path
        ``dest / "autograder"``, importable once ``dest`` is on ``sys.path``.
    """
    target = Path(dest) / "autograder"
    if target.exists():
        shutil.rmtree(target)
    target.mkdir(parents=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in STUDENT_SAFE:
        source = PACKAGE_DIR / name
        if source.is_dir():
            shutil.copytree(source, target / name, ignore=ignore)
        elif source.exists():
            shutil.copy2(source, target / name)
    return target
