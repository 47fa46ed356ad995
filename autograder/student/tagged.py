"""Read the tagged JSON of the precomputed visible cases (the grader's wire format).

``data/<assignment>.json`` is written by ``python -m autograder.student_data`` with the encoder
of :mod:`autograder.sandbox.wire`, the one plain-data format of the kit; this module is the
student side's reader of it, so that the bundle needs neither the sandbox nor pickle.

=====================  ==========================================================================
JSON                   Python value
=====================  ==========================================================================
number, str, bool      itself; ``null`` is ``None``
``{"__float__": s}``   ``nan``, ``inf`` or ``-inf``
``{"__complex__": …}`` a complex number ``[re, im]``
``{"__tuple__": …}``   a tuple
``{"__dict__": …}``    a dict from its ``[key, value]`` pairs
``{"__scalar__": …}``  a NumPy scalar of the given ``dtype``
``{"__ndarray__": …}`` a NumPy array of the given ``dtype`` and ``shape``
=====================  ==========================================================================

Examples
--------
>>> decode({"__tuple__": [{"__ndarray__": [1.0, {"__float__": "nan"}], "dtype": "float64",
...                        "shape": [2]}, None]})
(array([ 1., nan]), None)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

_NONFINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


def _number(item: Any) -> Any:
    """A scalar of a nested array: a number or a tagged float or complex."""
    if isinstance(item, dict):
        if set(item) == {"__float__"}:
            return _NONFINITE[item["__float__"]]
        if set(item) == {"__complex__"}:
            real, imag = (_number(part) for part in item["__complex__"])
            return complex(real, imag)
        raise ValueError(f"not a number: {item!r}")
    return item


def _nested(items: Any) -> Any:
    if isinstance(items, list):
        return [_nested(item) for item in items]
    return _number(items)


def decode(data: Any) -> Any:
    """The Python value that tagged JSON data stands for.

    Parameters
    ----------
    data : Any
        What :func:`json.loads` read from a file written with the wire encoder.

    Returns
    -------
    Any
        ``None``, numbers, strings, tuples, lists, dicts and NumPy arrays, as in the module's
        table.

    Raises
    ------
    ValueError
        For a dict that is not one of the tags.
    """
    if isinstance(data, list):
        return [decode(item) for item in data]
    if not isinstance(data, dict):
        return data
    keys = set(data)
    if keys in ({"__float__"}, {"__complex__"}):
        return _number(data)
    if keys == {"__tuple__"}:
        return tuple(decode(item) for item in data["__tuple__"])
    if keys == {"__dict__"}:
        return {decode(key): decode(value) for key, value in data["__dict__"]}
    if keys == {"__scalar__", "dtype"}:
        return np.array(_number(data["__scalar__"]), dtype=data["dtype"])[()]
    if keys == {"__ndarray__", "dtype", "shape"}:
        values = _nested(data["__ndarray__"])
        return np.array(values, dtype=data["dtype"]).reshape(data["shape"])
    raise ValueError(f"not a tagged value: keys {sorted(keys)}")
