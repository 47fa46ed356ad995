"""Plain data on the wire between the grader and the confined child: tagged JSON, never pickle.

Both sides use this one module: the parent encodes the calls' arguments and decodes the answers,
the child (which imports a read-only copy of this file, since it never imports :mod:`autograder`)
decodes the arguments and encodes the answers. Only these values cross:

=====================  ==========================================================================
Python value           JSON
=====================  ==========================================================================
``None``, ``bool``     ``null``, ``true``/``false``
``int``                a JSON integer (at most :data:`MAX_INT_DIGITS` digits)
``float``              a JSON number; ``nan``/``inf``/``-inf`` as ``{"__float__": "nan"}`` ...
``complex``            ``{"__complex__": [re, im]}``
``str``                a JSON string
``list``               a JSON list
``tuple``              ``{"__tuple__": [...]}``
``dict``               ``{"__dict__": [[key, value], ...]}``
NumPy scalar           ``{"__scalar__": value, "dtype": "float32"}``
``numpy.ndarray``      ``{"__ndarray__": nested lists, "dtype": "float64", "shape": [k, 2]}``
=====================  ==========================================================================

Arrays travel only with numeric or boolean dtypes (kinds ``b i u f c``); object, string and
structured arrays are refused. Subclasses of these types are encoded as their base type through
the base type's own methods, so a subclass whose ``tolist``, ``__iter__`` or ``__float__`` lies
cannot change what is sent. Every value is capped in depth, elements and encoded size.

Example
-------
>>> import numpy as np
>>> text = dumps((np.array([[1.0, float("nan")]]), None))
>>> value = loads(text)
>>> value[0].shape, value[1] is None
((1, 2), True)
"""

from __future__ import annotations

import json
import math

import numpy as np

#: Deepest nesting of lists, tuples and dicts that is encoded or decoded.
MAX_DEPTH = 32
#: Most scalars (array elements included) in one value.
MAX_ELEMENTS = 200_000
#: Longest encoded value, in characters of JSON.
MAX_BYTES = 4 << 20
#: Longest string, in characters.
MAX_STRING = 100_000
#: Most decimal digits of an integer.
MAX_INT_DIGITS = 400
#: Integers below this in size are sent and read as they are, without the digit count.
_SMALL_INT = 10**18

#: The dtype kinds that arrays and NumPy scalars may have: bool, signed, unsigned, float, complex.
ARRAY_KINDS = "biufc"
_NONFINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}
_TAGS = ("__float__", "__complex__", "__tuple__", "__set__", "__dict__", "__scalar__", "__ndarray__")


class WireError(ValueError):
    """A value that cannot be sent, or a message that is not valid tagged plain data."""


class Budget:
    """Counts the scalars of one value so that a huge or self-referencing one is stopped early.

    One budget can be shared by several values (pass it as ``budget=``), to cap them together.
    """

    def __init__(self, max_elements: int):
        self.left = max_elements

    def take(self, count: int = 1) -> None:
        self.left -= count
        if self.left < 0:
            raise WireError("the value has too many elements")


def _type_name(value) -> str:
    cls = type(value)
    module = getattr(cls, "__module__", "") or ""
    name = getattr(cls, "__qualname__", None) or getattr(cls, "__name__", "object")
    if not isinstance(module, str) or not isinstance(name, str):
        return "object"
    return name if module == "builtins" else f"{module}.{name}"


def _encode_float(x: float):
    if math.isfinite(x):
        return x
    return {"__float__": "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")}


def _encode_array(value: np.ndarray, budget: Budget):
    base = np.ndarray.view(value, np.ndarray)
    dtype = base.dtype
    if dtype.kind not in ARRAY_KINDS or dtype.fields is not None or dtype.subdtype is not None:
        raise WireError(f"an array of dtype {dtype.str!r} (only numeric or boolean arrays are sent)")
    budget.take(int(base.size))
    items = np.ndarray.tolist(base)
    # Only NaN and infinities need tags: a float array without them is its plain nested lists.
    if dtype.kind == "c" or (dtype.kind == "f" and not np.isfinite(base).all()):
        items = _encode_nested(items, base.ndim, dtype.kind)
    return {"__ndarray__": items, "dtype": dtype.name, "shape": [int(n) for n in base.shape]}


def _encode_nested(items, ndim: int, kind: str):
    """Tag non-finite floats and complex numbers inside the nested lists of ``tolist``."""
    if ndim == 0:
        if kind == "c":
            return {"__complex__": [_encode_float(items.real), _encode_float(items.imag)]}
        return _encode_float(items)
    return [_encode_nested(item, ndim - 1, kind) for item in items]


def encode(value, *, max_depth: int = MAX_DEPTH, max_elements: int = MAX_ELEMENTS,
           budget: Budget | None = None):
    """Turn plain data into JSON-ready tagged data.

    Parameters
    ----------
    value : plain data
        See the module's table.
    max_depth, max_elements : int
        Caps on nesting and on the number of scalars.
    budget : Budget, optional
        A budget shared with other values, used instead of ``max_elements``.

    Returns
    -------
    JSON-ready data (dicts only as tags).

    Raises
    ------
    WireError
        For any other type (the message names it), or when a cap is exceeded.
    """
    return _encode(value, max_depth, budget if budget is not None else Budget(max_elements))


def _encode(value, depth: int, budget: Budget):
    if depth < 0:
        raise WireError("the value is nested too deeply")
    budget.take()
    if value is None or value is True or value is False:
        return value
    # type(), not isinstance(): an object may fake __class__, a type cannot.
    cls = type(value)
    # The exact builtin types first (most of what is sent: names, messages, numbers).
    if cls is str:
        if len(value) > MAX_STRING:
            raise WireError(f"a string of more than {MAX_STRING} characters")
        return value
    if cls is float:
        return _encode_float(value)
    if issubclass(cls, np.ndarray):
        return _encode_array(value, budget)
    if issubclass(cls, np.generic):
        return _encode_scalar(value)
    if issubclass(cls, bool):
        return bool.__bool__(value)
    if issubclass(cls, int):
        number = int.__int__(value)
        if abs(number) >= 10**MAX_INT_DIGITS:
            raise WireError(f"an integer with more than {MAX_INT_DIGITS} digits")
        return number
    if issubclass(cls, float):
        return _encode_float(float.__float__(value))
    if issubclass(cls, complex):
        number = complex.__complex__(value)
        return {"__complex__": [_encode_float(number.real), _encode_float(number.imag)]}
    if issubclass(cls, str):
        text = str.__str__(value)
        if len(text) > MAX_STRING:
            raise WireError(f"a string of more than {MAX_STRING} characters")
        return text
    if issubclass(cls, list):
        items = [list.__getitem__(value, i) for i in range(list.__len__(value))]
        if _plain_scalars(items):
            budget.take(len(items))
            return items
        return [_encode(item, depth - 1, budget) for item in items]
    if issubclass(cls, tuple):
        items = [tuple.__getitem__(value, i) for i in range(tuple.__len__(value))]
        if _plain_scalars(items):
            budget.take(len(items))
            return {"__tuple__": items}
        return {"__tuple__": [_encode(item, depth - 1, budget) for item in items]}
    if issubclass(cls, (set, frozenset)):
        # A concept answer may be a set of names ({"x", "z"}); it travels as a tagged list.
        base = set if issubclass(cls, set) else frozenset
        items = list(base.__iter__(value))
        return {"__set__": [_encode(item, depth - 1, budget) for item in items]}
    if issubclass(cls, dict):
        pairs = list(dict.items(value))
        return {"__dict__": [[_encode(k, depth - 1, budget), _encode(v, depth - 1, budget)]
                             for k, v in pairs]}
    raise WireError(f"a {_type_name(value)}, which is not plain data")


def _plain_scalars(items: list) -> bool:
    """Whether every item is exactly a finite ``float``, a small ``int``, a ``bool`` or ``None``
    (a point, a row of numbers): such items are sent as they are, without a call per item."""
    for item in items:
        cls = type(item)
        if cls is float:
            if not math.isfinite(item):
                return False
        elif cls is int:
            if not -_SMALL_INT < item < _SMALL_INT:
                return False
        elif cls is not bool and item is not None:
            return False
    return True


def _encode_scalar(value: np.generic):
    dtype = np.dtype(type(value))
    if dtype.kind not in ARRAY_KINDS:
        raise WireError(f"a NumPy scalar of dtype {dtype.str!r}")
    array = np.array(value, dtype=dtype)
    return {"__scalar__": _encode_nested(np.ndarray.tolist(array), 0, dtype.kind)
            if dtype.kind in "fc" else np.ndarray.tolist(array), "dtype": dtype.name}


def dumps(value, *, max_bytes: int = MAX_BYTES, **caps) -> str:
    """Encode ``value`` (see :func:`encode`) as one line of JSON of at most ``max_bytes``."""
    text = json.dumps(encode(value, **caps), allow_nan=False, separators=(",", ":"))
    if len(text) > max_bytes:
        raise WireError(f"the value is too large ({len(text)} bytes encoded, at most {max_bytes})")
    return text


def decode(data, *, max_depth: int = MAX_DEPTH, max_elements: int = MAX_ELEMENTS,
           budget: Budget | None = None):
    """Turn tagged data (parsed JSON) back into plain Python and NumPy values (``budget`` as
    for :func:`encode`).

    Raises
    ------
    WireError
        For an unknown tag, a malformed tag, a disallowed dtype, a shape that does not match the
        data, or a cap exceeded.
    """
    return _decode(data, max_depth, budget if budget is not None else Budget(max_elements))


def _decode(data, depth: int, budget: Budget):
    if depth < 0:
        raise WireError("the value is nested too deeply")
    budget.take()
    cls = type(data)
    if cls is str:
        return data
    if cls is float:
        if not math.isfinite(data):
            raise WireError("a bare non-finite float")
        return data
    if cls is list and _plain_scalars(data):
        budget.take(len(data))
        return list(data)
    if data is None or isinstance(data, (bool, str)):
        return data
    if isinstance(data, int):
        if abs(data) >= 10**MAX_INT_DIGITS:
            raise WireError("an integer that is too long")
        return data
    if isinstance(data, float):
        if not math.isfinite(data):
            raise WireError("a bare non-finite float")
        return data
    if isinstance(data, list):
        return [_decode(item, depth - 1, budget) for item in data]
    if not isinstance(data, dict):
        raise WireError(f"unexpected JSON type {type(data).__name__}")
    return _decode_tag(data, depth, budget)


def _decode_float(data) -> float:
    if isinstance(data, dict) and set(data) == {"__float__"} and data["__float__"] in _NONFINITE:
        return _NONFINITE[data["__float__"]]
    if isinstance(data, (int, float)) and not isinstance(data, bool):
        if isinstance(data, float) and not math.isfinite(data):
            raise WireError("a bare non-finite float")
        return float(data)
    raise WireError("a malformed float")


def _decode_complex(data) -> complex:
    if isinstance(data, dict) and set(data) == {"__complex__"}:
        parts = data["__complex__"]
        if isinstance(parts, list) and len(parts) == 2:
            return complex(_decode_float(parts[0]), _decode_float(parts[1]))
    raise WireError("a malformed complex number")


def _checked_dtype(name) -> np.dtype:
    if not isinstance(name, str) or len(name) > 16:
        raise WireError("a malformed dtype")
    try:
        dtype = np.dtype(name)
    except TypeError as exc:
        raise WireError(f"an unknown dtype {name!r}") from exc
    if dtype.kind not in ARRAY_KINDS or dtype.fields is not None or dtype.subdtype is not None:
        raise WireError(f"a disallowed dtype {name!r}")
    return dtype


def _decode_tag(data: dict, depth: int, budget: Budget):
    keys = set(data)
    if keys == {"__float__"}:
        return _decode_float(data)
    if keys == {"__complex__"}:
        return _decode_complex(data)
    if keys == {"__tuple__"} and isinstance(data["__tuple__"], list):
        return tuple(_decode(item, depth - 1, budget) for item in data["__tuple__"])
    if keys == {"__set__"} and isinstance(data["__set__"], list):
        try:
            return frozenset(_decode(item, depth - 1, budget) for item in data["__set__"])
        except TypeError as exc:
            raise WireError("an unhashable set member") from exc
    if keys == {"__dict__"} and isinstance(data["__dict__"], list):
        result = {}
        for pair in data["__dict__"]:
            if not (isinstance(pair, list) and len(pair) == 2):
                raise WireError("a malformed dict entry")
            key = _decode(pair[0], depth - 1, budget)
            try:
                result[key] = _decode(pair[1], depth - 1, budget)
            except TypeError as exc:
                raise WireError("an unhashable dict key") from exc
        return result
    if keys == {"__scalar__", "dtype"}:
        dtype = _checked_dtype(data["dtype"])
        return _array_from(data["__scalar__"], dtype, [], budget)[()]
    if keys == {"__ndarray__", "dtype", "shape"}:
        dtype = _checked_dtype(data["dtype"])
        shape = data["shape"]
        if not (isinstance(shape, list) and len(shape) <= MAX_DEPTH
                and all(isinstance(n, int) and not isinstance(n, bool) and n >= 0 for n in shape)):
            raise WireError("a malformed array shape")
        return _array_from(data["__ndarray__"], dtype, shape, budget)
    if keys & set(_TAGS):
        raise WireError(f"a malformed tag {sorted(keys)}")
    raise WireError(f"an unknown tag {sorted(keys)[:3]}")


def _flatten(items, ndim: int, kind: str, out: list, budget: Budget) -> None:
    if ndim == 0:
        budget.take()
        if kind == "c":
            out.append(_decode_complex(items))
        elif kind == "f":
            out.append(_decode_float(items))
        elif kind == "b":
            if not isinstance(items, bool):
                raise WireError("a non-boolean in a boolean array")
            out.append(items)
        else:
            if not isinstance(items, int) or isinstance(items, bool):
                raise WireError("a non-integer in an integer array")
            out.append(items)
        return
    if not isinstance(items, list):
        raise WireError("array data that does not match its shape")
    for item in items:
        _flatten(item, ndim - 1, kind, out, budget)


def _array_from(items, dtype: np.dtype, shape: list, budget: Budget) -> np.ndarray:
    size = math.prod(shape)
    if size > budget.left:
        raise WireError("the array has too many elements")
    flat = _plain_flat(items, shape, dtype.kind)   # its nesting is checked as it is read
    if flat is not None:
        budget.take(size)
    else:
        flat = []
        _flatten(items, len(shape), dtype.kind, flat, budget)
        if len(flat) != size:
            raise WireError("array data that does not match its shape")
        _check_nesting(items, shape)
    try:
        return np.array(flat, dtype=dtype).reshape(shape)
    except (OverflowError, ValueError) as exc:
        raise WireError(f"array data that does not fit dtype {dtype.name}") from exc


#: Per dtype kind, the exact types an array's items may have on the fast path (anything else,
#: a tagged NaN included, goes item by item through :func:`_flatten`).
_PLAIN_ITEMS = {"f": (float, int), "i": (int,), "u": (int,), "b": (bool,)}


def _plain_flat(items, shape: list, kind: str) -> list | None:
    """The items of a vector's or a matrix's nested lists in order, when each is of a plain type
    for ``kind`` (finite floats) and the nesting matches ``shape``; None otherwise."""
    allowed = _PLAIN_ITEMS.get(kind)
    if allowed is None or not 1 <= len(shape) <= 2:
        return None
    rows = [items] if len(shape) == 1 else items
    if type(rows) is not list or (len(shape) == 2 and len(rows) != shape[0]):
        return None
    flat = []
    for row in rows:
        if type(row) is not list or len(row) != shape[-1]:
            return None
        for item in row:
            cls = type(item)
            if cls not in allowed or (cls is float and not math.isfinite(item)):
                return None
        flat.extend(row)
    return flat


def _check_nesting(items, shape: list) -> None:
    """Every level of the nested lists has exactly the length the shape says."""
    if not shape:
        return
    if not isinstance(items, list) or len(items) != shape[0]:
        raise WireError("array data that does not match its shape")
    for item in items:
        _check_nesting(item, shape[1:])


def loads(text: str, *, max_bytes: int = MAX_BYTES, **caps):
    """Parse one JSON text of at most ``max_bytes`` and decode it (see :func:`decode`)."""
    if len(text) > max_bytes:
        raise WireError(f"the message is too large ({len(text)} bytes)")
    try:
        data = json.loads(text, parse_constant=_refuse_constant)
    except (ValueError, RecursionError) as exc:
        raise WireError(f"not valid JSON: {exc}") from exc
    return decode(data, **caps)


def _refuse_constant(name):
    raise WireError(f"the bare JSON constant {name}")
