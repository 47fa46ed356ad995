"""The slerp reference against SciPy's Slerp: shorter way, q0 ≈ ±q1, extrapolation, array t."""

import doctest
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import solutions.slerp
from solutions.slerp import nlerp, slerp
from tests.oracles import (
    assert_close,
    assert_same_rotation,
    check_raises_value_error,
    check_slerp,
)


def unit(q):
    q = np.asarray(q, dtype=float)
    return q / np.linalg.norm(q)


Q0 = unit([0.1, -0.3, 0.2, 0.9])
Q1 = unit([0.5, 0.4, -0.6, 0.3])

SLERP_CASES = {
    "identity-to-quarter-turn": ([0, 0, 0, 1], [0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)], 0.5),
    "random-pair": (Q0, Q1, 0.3),
    "start": (Q0, Q1, 0.0),
    "end": (Q0, Q1, 1.0),
    "longer-way-given": (Q0, -Q1, 0.3),
    "equal": (Q0, Q0, 0.4),
    "nearly-equal": (Q0, unit(Q0 + 1e-12), 0.7),
    "nearly-equal-1e-8": (Q0, unit(Q0 + [1e-8, 0, -1e-8, 0]), 0.7),
    "opposite-signs": (Q0, -Q0, 0.4),
    "nearly-opposite": (Q0, -unit(Q0 + 1e-10), 0.6),
    "not-unit-inputs": (3 * Q0, 0.5 * Q1, 0.25),
    "extrapolate-after": (Q0, Q1, 1.5),
    "extrapolate-before": (Q0, Q1, -0.75),
    "extrapolate-far": (Q0, Q1, 7.0),
    "array-t": (Q0, Q1, [0.0, 0.25, 0.5, 1.0]),
    "array-t-outside": (Q0, Q1, np.array([-1.0, 2.0])),
    "array-t-one-value": (Q0, Q1, [0.5]),
    "array-t-empty": (Q0, Q1, []),
    "int-inputs": ([0, 0, 0, 1], [1, 0, 0, 0], 1),
}


@pytest.mark.parametrize("q0, q1, t", SLERP_CASES.values(), ids=SLERP_CASES.keys())
def test_slerp_matches_the_shorter_way_rotation(q0, q1, t):
    check_slerp(slerp, q0, q1, t)


@pytest.mark.parametrize("t", [0.0, 0.2, 0.5, 0.9, 1.0], ids=lambda t: f"t={t}")
def test_slerp_matches_scipys_slerp(t):
    expected = Slerp([0, 1], Rotation.from_quat([Q0, Q1]))([t]).as_quat()[0]
    assert_same_rotation(slerp(Q0, Q1, t), expected, 1e-12)


@pytest.mark.parametrize("q1", [Q1, -Q1, Q0, -Q0], ids=["other", "other-negated", "same", "negated"])
def test_slerp_at_zero_is_exactly_q0(q1):
    assert np.array_equal(slerp(3 * Q0, q1, 0), 3 * Q0 / np.linalg.norm(3 * Q0))


@pytest.mark.parametrize("q1", [Q1, -Q1], ids=["other", "other-negated"])
def test_slerp_at_one_is_plus_or_minus_q1(q1):
    assert_same_rotation(slerp(Q0, q1, 1), q1, 1e-15)


def test_slerp_of_an_array_is_the_slerps_of_its_values():
    t = np.linspace(-0.5, 1.5, 9)
    expected = np.array([slerp(Q0, Q1, value) for value in t])
    assert_close(slerp(Q0, Q1, t), expected, 1e-15)


@pytest.mark.parametrize("q1", [Q0, -Q0, unit(Q0 + 1e-15)], ids=["equal", "negated", "within-rounding"])
def test_slerp_is_finite_and_constant_when_the_ends_coincide(q1):
    assert_close(slerp(Q0, q1, [0.0, 0.3, 1.0, 2.0]), np.tile(Q0, (4, 1)), 1e-14)


NLERP_CASES = {
    "halfway": (Q0, Q1, 0.5, unit(Q0 + Q1)),
    "shorter-way": (Q0, -Q1, 0.5, unit(Q0 + Q1)),
    "start": (Q0, Q1, 0.0, Q0),
    "end": (Q0, Q1, 1.0, Q1),
    "equal": (Q0, Q0, 0.3, Q0),
    "not-unit-inputs": (2 * Q0, 5 * Q1, 0.5, unit(Q0 + Q1)),
}


@pytest.mark.parametrize("q0, q1, t, expected", NLERP_CASES.values(), ids=NLERP_CASES.keys())
def test_nlerp_normalises_the_shorter_way_lerp(q0, q1, t, expected):
    assert_close(nlerp(q0, q1, t), expected, 1e-15)


def test_nlerp_has_the_path_of_slerp_but_another_speed():
    nlerp_point, slerp_point = nlerp(Q0, Q1, 0.25), slerp(Q0, Q1, 0.25)
    assert_close(np.linalg.det(np.array([Q0, Q1, nlerp_point, slerp_point])), 0, 1e-15)
    assert not np.allclose(nlerp_point, slerp_point, atol=1e-6)


BAD_INPUT = {
    "slerp-q0-zero": (slerp, ([0, 0, 0, 0], Q1, 0.5), "q0"),
    "slerp-q1-shape": (slerp, (Q0, [0, 0, 1], 0.5), "q1"),
    "slerp-q1-nan": (slerp, (Q0, [np.nan, 0, 0, 1], 0.5), "q1"),
    "slerp-t-nan": (slerp, (Q0, Q1, np.nan), "t"),
    "slerp-t-2d": (slerp, (Q0, Q1, [[0.1, 0.2]]), "t"),
    "slerp-t-text": (slerp, (Q0, Q1, "half"), "t"),
    "slerp-t-infinite-in-array": (slerp, (Q0, Q1, [0.1, np.inf]), "t"),
    "nlerp-q0-shape": (nlerp, ([0, 0, 0, 1, 0], Q1, 0.5), "q0"),
    "nlerp-q1-zero": (nlerp, (Q0, [0, 0, 0, 0], 0.5), "q1"),
    "nlerp-t-array": (nlerp, (Q0, Q1, [0.1, 0.2]), "t"),
}


@pytest.mark.parametrize("func, args, argument", BAD_INPUT.values(), ids=BAD_INPUT.keys())
def test_slerp_bad_input_raises_value_error_naming_the_argument(func, args, argument):
    check_raises_value_error(func, args, argument)


def test_slerp_docstring_examples_hold():
    assert doctest.testmod(solutions.slerp, raise_on_error=True).attempted > 0
