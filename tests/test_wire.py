"""The plain-data wire format: what may cross between the grader and the child, and what may not."""

import json
import math

import numpy as np
import pytest

from autograder.student import wire

ROUND_TRIPS = {
    "none": None,
    "bools": [True, False],
    "int": 7,
    "big-int": 2**80,
    "float": 0.1,
    "nan": math.nan,
    "inf": math.inf,
    "minus-inf": -math.inf,
    "complex": 1 + 2j,
    "str": "clip_line",
    "tuple-of-arrays": (np.array([0.0, 1.0]), np.array([2.0, 3.0])),
    "nested": {"a": [1, (2, None)], 3: "x"},
    "float-array": np.array([[1.5, np.nan], [np.inf, -np.inf]]),
    "int-array": np.array([1, 2, 3], dtype=np.int32),
    "bool-array": np.array([True, False]),
    "complex-array": np.array([1 + 1j, np.nan + 0j]),
    "empty-array": np.zeros((0, 2)),
    "zero-d-array": np.array(3.25),
    "float32-scalar": np.float32(0.5),
    "int64-scalar": np.int64(-4),
    "bool-scalar": np.bool_(True),
    "set-of-names": frozenset({"x", "z"}),
    # Lists and tuples of plain scalars are sent as they are; NaN or a huge int among them
    # still takes the tagged path.
    "point-list": [0.5, -2.0, 3.0],
    "list-with-nan": [1.0, math.nan, -math.inf],
    "scalar-tuple": (1.0, 2, True, None),
    "list-with-a-huge-int": [10**30, 1],
    "float-array-without-nan": np.array([[0.25, -1.0], [3.0, 4.5]]),
}


def _same(a, b):
    if isinstance(a, np.ndarray):
        return (isinstance(b, np.ndarray) and a.dtype == b.dtype and a.shape == b.shape
                and np.array_equal(a, b, equal_nan=True))
    if isinstance(a, np.generic):
        return type(a) is type(b) and (a == b or (np.isnan(a) and np.isnan(b)))
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(map(_same, a, b))
    if isinstance(a, frozenset):
        return type(b) is frozenset and a == b
    if isinstance(a, dict):
        return type(b) is dict and a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return type(a) is type(b) and a == b


@pytest.mark.parametrize("value", ROUND_TRIPS.values(), ids=ROUND_TRIPS.keys())
def test_plain_data_survives_the_round_trip(value):
    assert _same(value, wire.loads(wire.dumps(value)))


def test_encoded_text_is_strict_json_without_bare_nan():
    text = wire.dumps([math.nan, np.array([np.inf])])
    assert "NaN" not in text and "Infinity" not in text
    json.loads(text, parse_constant=lambda name: pytest.fail(name))


class _LyingArray(np.ndarray):
    def tolist(self):
        return [[0.0, 0.0], [1.0, 1.0]]

    def __iter__(self):
        return iter([])


class _LyingFloat(float):
    def __float__(self):
        return 0.0

    def __repr__(self):
        return "0.0"


class _LyingList(list):
    def __iter__(self):
        return iter([1, 2, 3])


def test_a_lying_ndarray_subclass_is_sent_as_its_real_data():
    lying = np.array([[5.0, 6.0], [7.0, 8.0]]).view(_LyingArray)
    value = wire.loads(wire.dumps(lying))
    assert type(value) is np.ndarray
    np.testing.assert_array_equal(value, [[5.0, 6.0], [7.0, 8.0]])


def test_a_lying_float_subclass_is_sent_as_its_real_value():
    assert wire.loads(wire.dumps(_LyingFloat(2.5))) == 2.5


def test_a_lying_list_subclass_is_sent_as_its_real_items():
    assert wire.loads(wire.dumps(_LyingList([7, 8]))) == [7, 8]


@pytest.mark.parametrize("value", [
    np.array([object(), 1], dtype=object),
    np.array(["a", "b"]),
    np.zeros(2, dtype=[("x", float)]),
    b"bytes",
    object(),
    {1, object()},
    lambda: 0,
], ids=["object-array", "string-array", "structured-array", "bytes", "object",
        "set-with-an-object", "function"])
def test_values_that_are_not_plain_data_are_refused_with_their_type(value):
    with pytest.raises(wire.WireError, match=r"\S"):
        wire.dumps(value)


def test_the_refusal_names_the_type():
    class Secret:
        pass

    with pytest.raises(wire.WireError, match="Secret"):
        wire.encode(Secret())


def test_a_lying_float_among_plain_ones_is_sent_as_its_real_value():
    assert wire.loads(wire.dumps([1.0, _LyingFloat(2.5), 3.0])) == [1.0, 2.5, 3.0]
    assert wire.loads(wire.dumps((1.0, _LyingFloat(2.5)))) == (1.0, 2.5)


def test_a_list_of_too_many_plain_floats_is_refused():
    with pytest.raises(wire.WireError, match="too many elements"):
        wire.encode([0.5] * (wire.MAX_ELEMENTS + 1))


def test_a_self_referencing_list_is_stopped_by_the_depth_cap():
    loop = []
    loop.append(loop)
    with pytest.raises(wire.WireError, match="nested too deeply"):
        wire.encode(loop)


def test_an_array_with_too_many_elements_is_refused():
    with pytest.raises(wire.WireError, match="too many elements"):
        wire.encode(np.zeros(wire.MAX_ELEMENTS + 1))


def test_an_encoded_value_over_the_byte_cap_is_refused():
    with pytest.raises(wire.WireError, match="too large"):
        wire.dumps("x" * 5000, max_bytes=1000)


def test_an_integer_with_too_many_digits_is_refused():
    with pytest.raises(wire.WireError, match="digits"):
        wire.encode(10 ** (wire.MAX_INT_DIGITS + 1))


@pytest.mark.parametrize("text", [
    '{"__pickle__": "gASV"}',
    '{"__ndarray__": [1, 2], "dtype": "object", "shape": [2]}',
    '{"__ndarray__": [1, 2], "dtype": "<U3", "shape": [2]}',
    '{"__ndarray__": [1, 2, 3], "dtype": "float64", "shape": [2]}',
    '{"__ndarray__": [[1, 2], [3]], "dtype": "float64", "shape": [2, 2]}',
    '{"__ndarray__": [1, "a"], "dtype": "float64", "shape": [2]}',
    '{"__ndarray__": [300], "dtype": "uint8", "shape": [1]}',
    '{"__ndarray__": [1], "dtype": "float64", "shape": [-1]}',
    '{"__ndarray__": [true, 1.0], "dtype": "float64", "shape": [2]}',
    '{"__ndarray__": [1.5, 2], "dtype": "int64", "shape": [2]}',
    '{"__ndarray__": [1, 0], "dtype": "bool", "shape": [2]}',
    '{"__ndarray__": [[1.0, 2.0], [3.0, 4.0]], "dtype": "float64", "shape": [4]}',
    '{"__ndarray__": [[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]], "dtype": "float64", "shape": [2, 3]}',
    '{"__float__": "pi"}',
    '{"__tuple__": [1], "extra": 2}',
    '{"plain": "object"}',
    "NaN",
    "[1, 2",
], ids=["pickle-tag", "object-dtype", "string-dtype", "shape-too-small", "ragged", "string-in-array",
        "out-of-range", "negative-shape", "bool-in-float-array", "float-in-int-array",
        "int-in-bool-array", "matrix-as-vector", "rows-and-columns-swapped", "unknown-float", "extra-key", "untagged-object",
        "bare-nan", "truncated"])
def test_messages_that_are_not_tagged_plain_data_are_rejected(text):
    with pytest.raises(wire.WireError):
        wire.loads(text)


def test_decoding_never_yields_an_object_array():
    value = wire.loads('{"__ndarray__": [[1, 2]], "dtype": "int64", "shape": [1, 2]}')
    assert value.dtype == np.int64 and value.shape == (1, 2)


def test_a_set_arrives_as_a_frozenset():
    assert wire.loads(wire.dumps({"x", "z"})) == frozenset({"x", "z"})
