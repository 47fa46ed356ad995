"""The precomputed visible cases, as ``check`` reads them from ``data/<assignment>.json``.

The files are written in the kit by ``python -m autograder.student_data`` (see
:mod:`autograder.student_data`); here they are only read, so the student's side needs neither
the reference solutions nor the hidden cases.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from .. import ASSIGNMENTS
from .tagged import decode

DATA_DIR = Path(__file__).resolve().parent / "data"


@dataclass(frozen=True)
class VisibleCase:
    """One visible case with the reference's answer and the misconception models' answers.

    Attributes
    ----------
    case_id : str
        ``"<function>/<label>"``.
    function : str
    about : str
        What the case checks, in a few words.
    comparison : str
        A key of :data:`autograder.compare.COMPARISONS`.
    tolerance : dict
        Options of the comparison (``atol``, ``rtol``, ``order``, ...).
    raises : str or None
        The exception the contract asks for on this input, else ``None``.
    args : tuple
    kwargs : dict
    inputs : dict
        Parameter name -> value, for display.
    expected : Any
        The reference's answer (``None`` when ``raises`` is set).
    models : dict
        Misconception id -> that model's answer (a :class:`autograder.compare.Raised` where the
        model raises).
    """

    case_id: str
    function: str
    about: str
    comparison: str
    tolerance: dict
    raises: str | None
    args: tuple
    kwargs: dict
    inputs: dict
    expected: Any
    models: dict = field(default_factory=dict)

    @property
    def label(self) -> str:
        return self.case_id.split("/", 1)[-1]

    def __hash__(self) -> int:
        return hash(self.case_id)


@dataclass(frozen=True)
class FunctionCases:
    """The visible cases of one graded function."""

    assignment: str
    function: str
    points: float
    parameters: tuple
    cases: tuple


def _answer(record: dict) -> Any:
    if "raised" in record:
        from ..compare import Raised

        return Raised(record["raised"], record.get("message", ""))
    return decode(record["value"])


def _inputs(parameters, args, kwargs) -> dict:
    inputs = dict(zip(parameters, args))
    extra = args[len(parameters):]
    inputs.update({f"arg{len(parameters) + i}": value for i, value in enumerate(extra)})
    inputs.update(kwargs)
    return inputs


@lru_cache(maxsize=None)
def load(assignment: str) -> dict[str, FunctionCases]:
    """The visible cases of every graded function of ``assignment``, by function name."""
    data = json.loads((DATA_DIR / f"{assignment}.json").read_text(encoding="utf-8"))
    result = {}
    for name, entry in data["functions"].items():
        parameters = tuple(entry["parameters"])
        cases = []
        for record in entry["cases"]:
            args, kwargs = decode(record["args"]), decode(record["kwargs"])
            cases.append(VisibleCase(
                case_id=record["case_id"], function=name, about=record["about"],
                comparison=record["comparison"], tolerance=decode(record["tolerance"]),
                raises=record["raises"], args=tuple(args), kwargs=dict(kwargs),
                inputs=_inputs(parameters, args, kwargs), expected=decode(record["expected"]),
                models={model: _answer(answer) for model, answer in record["models"].items()}))
        result[name] = FunctionCases(assignment, name, float(entry["points"]), parameters,
                                     tuple(cases))
    return result


def find(function: str) -> FunctionCases | None:
    """The visible cases of a graded function, whichever assignment it belongs to."""
    for assignment in ASSIGNMENTS:
        if not (DATA_DIR / f"{assignment}.json").exists():
            continue
        cases = load(assignment).get(function)
        if cases is not None:
            return cases
    return None


def known_functions() -> list[str]:
    """Every graded function that has visible cases, in the assignments' order."""
    names = []
    for assignment in ASSIGNMENTS:
        if (DATA_DIR / f"{assignment}.json").exists():
            names += list(load(assignment))
    return names
