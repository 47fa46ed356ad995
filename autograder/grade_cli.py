"""The ``grade`` command: one submission to Gradescope's ``results.json`` (and feedback pages).

``python -m autograder grade --assignment NAME SUBMISSION --results FILE [--html FILE]
[--seed N] [--figures-dir DIR]``. Exit 0 whenever a result was written, however low the score;
2 with a one-line message on stderr for an unknown assignment or a path that cannot be read.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from . import ASSIGNMENTS

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("submission", help="the student's .ipynb or .py file, or a folder holding "
                                           "it (as Gradescope's /autograder/submission/)")
    parser.add_argument("--assignment", required=True, help=f"one of {', '.join(ASSIGNMENTS)}")
    parser.add_argument("--results", required=True, help="where to write results.json")
    parser.add_argument("--html", help="also write the feedback page, pictures embedded")
    parser.add_argument("--seed", type=int, default=None,
                        help="seed of the hidden random cases (e.g. per student)")
    parser.add_argument("--figures-dir", help="also save one comparison picture per function")
    parser.add_argument("--libraries", choices=("report", "forbid"), default="report",
                        help="library policy: report which graded function called SciPy's "
                             "rotations, transforms3d, pytransform3d, numpy-quaternion or "
                             "Shapely (default), or score such a function 0 (forbid)")


def submission_in(folder: Path, assignment: str) -> Path | str:
    """The file to grade in a submission folder, or why there is none.

    ``<assignment>.ipynb`` when it is there, else the folder's only notebook, else its only
    ``.py`` file; only regular files directly in the folder count (a link is not followed).
    """
    files = [p for p in sorted(folder.iterdir()) if p.is_file() and not p.is_symlink()]
    named = [p for p in files if p.name == f"{assignment}.ipynb"]
    notebooks = [p for p in files if p.suffix == ".ipynb"]
    modules = [p for p in files if p.suffix == ".py"]
    for choice in (named, notebooks, modules):
        if len(choice) == 1:
            return choice[0]
    if notebooks or modules:
        return (f"the submission holds several files ({', '.join(p.name for p in files[:6])}); "
                f"hand in one notebook, {assignment}.ipynb")
    return f"the submission holds no notebook; hand in {assignment}.ipynb"


def _error(message: str) -> int:
    print(f"python -m autograder grade: error: {message}", file=sys.stderr)
    return 2


def run(args: argparse.Namespace) -> int:
    from .imports import without_iri_grammars

    without_iri_grammars()
    from .grade import grade_file
    from .results_json import to_gradescope

    if args.assignment not in ASSIGNMENTS:
        return _error(f"unknown assignment {args.assignment!r}; choose one of "
                      f"{', '.join(ASSIGNMENTS)}")
    submission = Path(args.submission)
    if submission.is_dir():
        found = submission_in(submission, args.assignment)
        if isinstance(found, str):
            from .grade import unread_result

            result = unread_result(args.assignment, found, args.seed)
        else:
            result = grade_file(found, args.assignment, seed=args.seed,
                                libraries=args.libraries)
    elif not submission.is_file() or not os.access(submission, os.R_OK):
        return _error(f"cannot read the submission {str(submission)!r}")
    else:
        result = grade_file(submission, args.assignment, seed=args.seed,
                            libraries=args.libraries)
    results_path = Path(args.results)
    results_path.parent.mkdir(parents=True, exist_ok=True)
    results_path.write_text(json.dumps(to_gradescope(result), indent=2, allow_nan=False) + "\n",
                            encoding="utf-8")
    if args.figures_dir:
        from .student.plots import save_figures

        save_figures(result, args.figures_dir)
    if args.html:
        from .feedback_html import render_page

        html_path = Path(args.html)
        html_path.parent.mkdir(parents=True, exist_ok=True)
        html_path.write_text(render_page(result), encoding="utf-8")   # pictures embedded
    return 0
