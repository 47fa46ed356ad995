"""Write the visible cases that the student-side ``check`` runs: ``python -m autograder.student_data``.

For each assignment, ``autograder/student/data/<assignment>.json`` holds every **visible** case of
every graded function with the reference's answer and the answers of each misconception model on
it (so that ``check`` can name a misconception without the reference or the models). The file is
generated here, in the kit, from :mod:`autograder.cases`, the reference :mod:`solutions` and
:mod:`autograder.misconceptions`; it is committed, and ``tests/test_student_data.py`` proves that
the committed files equal a fresh generation and hold no hidden case.

Values are stored in the wire format of :mod:`autograder.sandbox.wire` (tagged JSON: arrays,
tuples and NaN survive), read back on the student's side by :mod:`autograder.student.tagged`.
This module is the kit's, never the student's: it imports the reference and the hidden cases.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from . import ASSIGNMENTS
from .sandbox import wire

DATA_DIR = Path(__file__).resolve().parent / "student" / "data"
FORMAT = 1


def _answer(function, case) -> dict:
    """``{"value": tagged}`` or ``{"raised": name, "message": text}`` for one call."""
    try:
        value = function(*case.args, **case.kwargs)
    except Exception as exc:  # a model may raise where the misconception would
        return {"raised": type(exc).__name__, "message": str(exc)}
    return {"value": wire.encode(value)}


def _case_record(case, expected, models: dict) -> dict:
    return {
        "case_id": case.case_id,
        "about": case.about,
        "comparison": case.comparison,
        "tolerance": wire.encode(dict(case.tolerance)),
        "raises": case.raises,
        "args": wire.encode(tuple(case.args)),
        "kwargs": wire.encode(dict(case.kwargs)),
        "expected": wire.encode(expected),
        "models": {model_id: _answer(model, case) for model_id, model in sorted(models.items())},
    }


def build(assignment: str) -> dict:
    """The data of one assignment's visible cases, ready for :func:`json.dumps`.

    Parameters
    ----------
    assignment : str
        One of :data:`autograder.ASSIGNMENTS`.

    Returns
    -------
    dict
        ``{"format", "assignment", "about", "functions": {name: {"points", "parameters",
        "cases": [...]}}}``, functions in the contract's order.
    """
    from . import cases as case_modules
    from . import misconceptions

    module = case_modules.load(assignment)
    visible = [case for case in module.cases() if case.visible]
    functions = {}
    for name, points in module.FUNCTIONS.items():
        models = misconceptions.models_for(assignment, name)
        functions[name] = {
            "points": float(points),
            "parameters": list(module.PARAMETERS[name]),
            "cases": [_case_record(case, case_modules.expected(case), models)
                      for case in visible if case.function == name],
        }
    return {
        "format": FORMAT,
        "assignment": assignment,
        "about": (f"The visible cases of the {assignment} assignment for check(); written by "
                  "`python -m autograder.student_data`, do not edit by hand."),
        "functions": functions,
    }


def _line(value) -> str:
    return json.dumps(value, ensure_ascii=False, allow_nan=False, separators=(", ", ": "))


def render(assignment: str) -> str:
    """The file's text for one assignment: stable, one case per line (so diffs read per case)."""
    data = build(assignment)
    lines = ["{", f' "format": {_line(data["format"])},',
             f' "assignment": {_line(data["assignment"])},', f' "about": {_line(data["about"])},',
             ' "functions": {']
    names = list(data["functions"])
    for index, name in enumerate(names):
        entry = data["functions"][name]
        lines += [f"  {_line(name)}: {{", f'   "points": {_line(entry["points"])},',
                  f'   "parameters": {_line(entry["parameters"])},', '   "cases": [']
        records = [f"    {_line(record)}" for record in entry["cases"]]
        lines += [record + ("," if i < len(records) - 1 else "") for i, record in enumerate(records)]
        lines += ["   ]", "  }" + ("," if index < len(names) - 1 else "")]
    lines += [" }", "}"]
    text = "\n".join(lines) + "\n"
    json.loads(text)  # the hand-made layout must still be JSON
    return text


def write(out_dir: Path = DATA_DIR, assignments=ASSIGNMENTS) -> list[Path]:
    """Write ``<assignment>.json`` for each assignment into ``out_dir``; returns the paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for assignment in assignments:
        path = out_dir / f"{assignment}.json"
        path.write_text(render(assignment), encoding="utf-8")
        paths.append(path)
    return paths


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m autograder.student_data",
        description="Write the visible cases of the student-side check.")
    parser.add_argument("--out", type=Path, default=DATA_DIR,
                        help="folder for the <assignment>.json files (default: the package's)")
    parser.add_argument("assignments", nargs="*", metavar="ASSIGNMENT",
                        help=f"assignments to write, of {', '.join(ASSIGNMENTS)} (default: all)")
    args = parser.parse_args(argv)
    unknown = sorted(set(args.assignments) - set(ASSIGNMENTS))
    if unknown:
        parser.error(f"unknown assignment(s) {', '.join(unknown)}; choose from "
                     f"{', '.join(ASSIGNMENTS)}")
    for path in write(args.out, args.assignments or ASSIGNMENTS):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
