"""``python -m autograder demo`` (``make demo``): the instructor's job, end to end, on the example class.

From a fresh clone: build the kit's nbgrader course and its release (``nbgrader
generate_assignment``), generate the example class (``examples/make_class.py``), grade it with
``grade-class`` (gradebook, ``autograded/``, CSVs, Gradescope-style results, feedback pages with
pictures), print the summary table and say where everything is.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DEFAULT_OUT = REPO / "build" / "demo"


def add_arguments(parser) -> None:
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT,
                        help=f"where the demo's course goes (default {DEFAULT_OUT})")
    parser.add_argument("--workers", type=int, default=None,
                        help="local worker processes (default: the cores available)")
    parser.add_argument("--student", action="append",
                        help="only this student of the example class (repeatable)")


def example_class_module():
    """``examples.make_class``, importable from a clone (the repository root on sys.path)."""
    if str(REPO) not in sys.path:
        sys.path.insert(0, str(REPO))
    from examples import make_class

    return make_class


def feedback_example(outcome):
    """A feedback page worth opening first: one with a diagnosis, else any."""
    diagnosed = sorted(outcome.pages[key] for key in outcome.pages
                       for row in outcome.rows
                       if (row.submission.student, row.submission.assignment) == key
                       and row.result is not None
                       and any(f.diagnosis for f in row.result.functions))
    return diagnosed[0] if diagnosed else min(outcome.pages.values(), default=None)


def run(args) -> int:
    from .classroom.cli import grade_class, where_text

    make_class = example_class_module()
    course = Path(args.out) / "course"
    if course.exists():
        shutil.rmtree(course)
    print(f"building the course, its release and the example class in {course} ...", flush=True)
    make_class.make_class(course, students=args.student)
    print("grading the class with `python -m autograder grade-class` ...", flush=True)
    outcome = grade_class(course, workers=args.workers)
    print()
    print(outcome.reports["summary"].read_text(encoding="utf-8"))
    print(where_text(outcome))
    example = feedback_example(outcome)
    if example is not None:
        print(f"open a feedback page, e.g. {example}")
    print("nbgrader sees the same scores: cd "
          f"{course} && nbgrader export  (or formgrader, or nbgrader generate_feedback)")
    return 1 if outcome.failed else 0
