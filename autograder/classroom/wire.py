"""An :class:`~autograder.report.AssignmentResult` as plain JSON, and back.

Results cross process and machine boundaries (a pool worker, a Dask worker) and are kept in the
resume journal, so they travel as JSON text: nothing is unpickled on the way back. NumPy arrays
keep their dtype and shape, tuples stay tuples, NaN and infinities survive (Python's JSON writes
them as ``NaN``/``Infinity``), and anything else is kept as its ``repr`` — a value from a submission
is only ever shown, never trusted.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, fields
from typing import Any

import numpy as np

from ..report import AssignmentResult, CaseResult, FunctionResult

_ARRAY, _TUPLE, _REPR = "__ndarray__", "__tuple__", "__repr__"


def encode_value(value: Any) -> Any:
    """A JSON-ready form of one decoded value (see :func:`decode_value`)."""
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, (int, float)) and not isinstance(value, np.generic):
        return value
    if isinstance(value, np.generic):
        return encode_value(value.item())
    if isinstance(value, complex):
        return {_REPR: repr(value)}
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "biuf":
            return {_ARRAY: value.tolist(), "dtype": value.dtype.str, "shape": list(value.shape)}
        return {_REPR: repr(value)}
    if isinstance(value, tuple):
        return {_TUPLE: [encode_value(v) for v in value]}
    if isinstance(value, list):
        return [encode_value(v) for v in value]
    if isinstance(value, dict) and all(isinstance(k, str) for k in value):
        return {k: encode_value(v) for k, v in value.items()}
    return {_REPR: repr(value)}


def decode_value(value: Any) -> Any:
    """The inverse of :func:`encode_value` (a ``repr`` stays a string)."""
    if isinstance(value, list):
        return [decode_value(v) for v in value]
    if isinstance(value, dict):
        if _ARRAY in value:
            array = np.array(value[_ARRAY], dtype=np.dtype(value["dtype"]))
            return array.reshape(value["shape"])
        if _TUPLE in value:
            return tuple(decode_value(v) for v in value[_TUPLE])
        if _REPR in value:
            return value[_REPR]
        return {k: decode_value(v) for k, v in value.items()}
    return value


def result_to_data(result: AssignmentResult) -> dict:
    """The result as a JSON-ready dict."""
    data = asdict(result)
    for function in data["functions"]:
        for case in function["cases"]:
            for name in ("inputs", "expected", "returned"):
                case[name] = encode_value(case[name])
            if case["error"] is not None and not math.isfinite(case["error"]):
                case["error"] = float(case["error"])
    return data


def result_from_data(data: dict) -> AssignmentResult:
    """The :class:`AssignmentResult` that :func:`result_to_data` described."""
    case_names = {f.name for f in fields(CaseResult)}
    function_names = {f.name for f in fields(FunctionResult)} - {"cases"}
    functions = []
    for function in data["functions"]:
        cases = []
        for case in function["cases"]:
            values = {k: v for k, v in case.items() if k in case_names}
            for name in ("inputs", "expected", "returned"):
                values[name] = decode_value(values[name])
            cases.append(CaseResult(**values))
        values = {k: v for k, v in function.items() if k in function_names}
        functions.append(FunctionResult(**values, cases=cases))
    return AssignmentResult(
        assignment=data["assignment"],
        functions=functions,
        notes=list(data.get("notes", [])),
        confinement=data.get("confinement", "bubblewrap"),
        seed=data.get("seed"),
    )


def result_to_json(result: AssignmentResult) -> str:
    return json.dumps(result_to_data(result), sort_keys=True)


def result_from_json(text: str) -> AssignmentResult:
    return result_from_data(json.loads(text))
