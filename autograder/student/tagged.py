"""Plain JSON with tags for the values JSON has no word for: arrays, tuples, NaN and infinities.

The precomputed visible cases in ``data/<assignment>.json`` are stored this way, so that they are
readable and diffable and can be loaded without unpickling anything.

============================  ==========================================================
Python value                  JSON
============================  ==========================================================
``None``, bool, int, str      themselves
finite float                  a number
NaN, +inf, -inf               ``{"__float__": "nan"}``, ``"inf"``, ``"-inf"``
tuple                         ``{"__tuple__": [items]}``
list                          a list of items
dict with str keys            ``{"__dict__": {key: item}}`` (so a key can never look like a tag)
``numpy.ndarray``             ``{"__ndarray__": nested list, "dtype": "float64", "shape": [..]}``
NumPy scalar                  the Python scalar it holds
============================  ==========================================================

Examples
--------
>>> import numpy as np
>>> decode(encode((np.array([1.0, float("nan")]), None)))
(array([ 1., nan]), None)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

_SPECIAL_FLOATS = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


def _encode_float(value: float) -> Any:
    if math.isnan(value):
        return {"__float__": "nan"}
    if math.isinf(value):
        return {"__float__": "inf" if value > 0 else "-inf"}
    return value


def encode(value: Any) -> Any:
    """Turn a value made of the types in the module's table into JSON-ready data.

    Parameters
    ----------
    value : Any
        ``None``, bool, int, float, str, tuple, list, dict with str keys, NumPy arrays and
        scalars, nested in any way.

    Returns
    -------
    Any
        Data that :func:`json.dumps` writes with ``allow_nan=False``.

    Raises
    ------
    TypeError
        For any other type (a function, an object), which has no place in the data.
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.generic):
        return encode(value.item())
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        return _encode_float(value)
    if isinstance(value, np.ndarray):
        if value.dtype.kind not in "biuf":
            raise TypeError(f"cannot encode an array of dtype {value.dtype}")
        flat = [_encode_float(float(x)) if value.dtype.kind == "f" else x.item()
                for x in value.ravel()]
        return {"__ndarray__": np.array(flat, dtype=object).reshape(value.shape).tolist()
                if value.ndim else flat[0],
                "dtype": value.dtype.str.lstrip("<>=|") if value.dtype.kind != "b" else "bool",
                "shape": list(value.shape)}
    if isinstance(value, tuple):
        return {"__tuple__": [encode(item) for item in value]}
    if isinstance(value, list):
        return [encode(item) for item in value]
    if isinstance(value, dict):
        if not all(isinstance(key, str) for key in value):
            raise TypeError("only dicts with str keys can be encoded")
        return {"__dict__": {key: encode(item) for key, item in value.items()}}
    raise TypeError(f"cannot encode a value of type {type(value).__name__}")


def _decode_float(item: Any) -> Any:
    if isinstance(item, dict) and set(item) == {"__float__"}:
        return _SPECIAL_FLOATS[item["__float__"]]
    return item


def _decode_nested(item: Any) -> Any:
    if isinstance(item, list):
        return [_decode_nested(x) for x in item]
    return _decode_float(item)


def decode(data: Any) -> Any:
    """Invert :func:`encode`.

    Parameters
    ----------
    data : Any
        What :func:`json.loads` read from data written by :func:`encode`.

    Returns
    -------
    Any
        The original value; arrays come back with their dtype and shape.

    Raises
    ------
    ValueError
        For a dict that carries no known tag.
    """
    if isinstance(data, list):
        return [decode(item) for item in data]
    if not isinstance(data, dict):
        return data
    if set(data) == {"__float__"}:
        return _decode_float(data)
    if set(data) == {"__tuple__"}:
        return tuple(decode(item) for item in data["__tuple__"])
    if set(data) == {"__dict__"}:
        return {key: decode(item) for key, item in data["__dict__"].items()}
    if set(data) == {"__ndarray__", "dtype", "shape"}:
        values = _decode_nested(data["__ndarray__"])
        return np.array(values, dtype=data["dtype"]).reshape(data["shape"])
    raise ValueError(f"not a tagged value: keys {sorted(data)}")
