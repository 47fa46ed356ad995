"""Cases of the ``slerp`` assignment: normalised lerp and spherical linear interpolation.

The hand-picked cases are the ones the lecture warns about: the shorter way round (q0 · q1 < 0),
constant angular speed (lerp speeds up in the middle), q0 = q1 and q0 ≈ ±q1 (no division by
sin Ω ≈ 0), t outside [0, 1], an array of t, and ``slerp(q0, q1, 0)`` returning exactly q0.
"""

from __future__ import annotations

import math

import numpy as np

from . import Case, case, in_contract_order, seed_or_default

__all__ = ["FUNCTIONS", "PARAMETERS", "cases", "COINCIDENT_DOT"]

FUNCTIONS: dict[str, float] = {"nlerp": 2.0, "slerp": 4.0}

PARAMETERS: dict[str, tuple[str, ...]] = {"nlerp": ("q0", "q1", "t"), "slerp": ("q0", "q1", "t")}

#: |q0 · q1| above this: the two orientations (nearly) coincide, where naive slerp divides by ~0.
COINCIDENT_DOT = 1.0 - 1e-12


def _quat(axis, angle) -> list[float]:
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return [*(math.sin(angle / 2) * n), math.cos(angle / 2)]


def _minus(q) -> list[float]:
    return [-c for c in q]


ONE = [0.0, 0.0, 0.0, 1.0]
Z_QUARTER = _quat((0.0, 0.0, 1.0), math.pi / 2)
WIDE = _quat((1.0, 1.0, 0.0), 2.4)
GENERIC_A = _quat((0.2, -1.0, 0.5), 0.7)
GENERIC_B = _quat((1.0, 0.4, -0.3), 2.0)
NEAR = _quat((0.0, 1.0, 0.0), 1e-9)


def _handpicked() -> list[Case]:
    pairs = [
        # label, q0, q1, t, comparison, visible, about
        ("t-zero-gives-q0", GENERIC_A, GENERIC_B, 0.0, "quaternion_signed", True,
         "t = 0 gives exactly q0"),
        ("t-one", GENERIC_A, GENERIC_B, 1.0, "quaternion", True, "t = 1 gives ±q1"),
        ("half-way", ONE, Z_QUARTER, 0.5, "quaternion", True, "half of 90° about z"),
        ("quarter-of-wide-turn", ONE, WIDE, 0.25, "quaternion", False,
         "a quarter of the way through a wide turn: constant speed"),
        ("shorter-way", GENERIC_A, _minus(GENERIC_B), 0.3, "quaternion", True,
         "q0 · q1 < 0: the shorter way round"),
        ("shorter-way-wide", ONE, _minus(WIDE), 0.6, "quaternion", False,
         "q0 · q1 < 0 on a wide turn"),
        ("equal", GENERIC_A, GENERIC_A, 0.4, "quaternion", False, "q0 = q1"),
        ("nearly-equal", ONE, NEAR, 0.5, "quaternion", False, "q0 ≈ q1"),
        ("nearly-opposite", ONE, _minus(NEAR), 0.5, "quaternion", False,
         "q0 ≈ −q1: the same orientation"),
        ("opposite", GENERIC_B, _minus(GENERIC_B), 0.7, "quaternion", False,
         "q1 = −q0: the same orientation"),
        ("extrapolate-before", ONE, Z_QUARTER, -0.5, "quaternion", False, "t < 0 extrapolates"),
        ("extrapolate-after", GENERIC_A, GENERIC_B, 1.5, "quaternion", False,
         "t > 1 extrapolates"),
        ("integer-t", ONE, Z_QUARTER, 1, "quaternion", False, "t given as an int"),
    ]
    result = []
    for function in ("nlerp", "slerp"):
        for label, q0, q1, t, comparison, visible, about in pairs:
            if function == "nlerp" and comparison == "quaternion_signed":
                comparison = "quaternion"
            result.append(case(function, label, q0, q1, t, visible=visible and (
                function == "slerp" or label in ("half-way", "shorter-way")),
                comparison=comparison, about=about))
    path_t = [0.0, 0.25, 0.5, 0.75, 1.0]
    result += [
        case("slerp", "array-t", ONE, WIDE, path_t, visible=True, comparison="quaternion_path",
             about="an array of t: one quaternion per t"),
        case("slerp", "array-t-shorter-way", GENERIC_A, _minus(GENERIC_B), path_t,
             comparison="quaternion_path", about="an array of t, the shorter way"),
        case("slerp", "array-t-nearly-equal", ONE, NEAR, [0.0, 0.5, 1.0],
             comparison="quaternion_path", about="an array of t, q0 ≈ q1"),
        case("slerp", "array-t-outside", ONE, Z_QUARTER, [-1.0, 2.0],
             comparison="quaternion_path", about="an array of t outside [0, 1]"),
        case("slerp", "bad-q0-shape", [0.0, 0.0, 1.0], ONE, 0.5, raises="ValueError",
             about="three numbers are not a quaternion"),
        case("nlerp", "bad-q1-shape", ONE, [0.0, 1.0], 0.5, raises="ValueError",
             about="two numbers are not a quaternion"),
    ]
    return result


def _random_unit(rng: np.random.Generator) -> np.ndarray:
    vector = rng.normal(size=4)
    return vector / np.linalg.norm(vector)


def _random_cases(seed: int) -> list[Case]:
    rng = np.random.default_rng([seed, 4])
    result = []
    for index in range(8):
        q0, q1, t = _random_unit(rng), _random_unit(rng), float(rng.uniform(-0.2, 1.2))
        result.append(case("nlerp", f"random-{index}", q0, q1, t, comparison="quaternion",
                           about="random orientations"))
        q0, q1, t = _random_unit(rng), _random_unit(rng), float(rng.uniform(-0.2, 1.2))
        result.append(case("slerp", f"random-{index}", q0, q1, t, comparison="quaternion",
                           about="random orientations"))
    for index in range(3):
        q0, q1 = _random_unit(rng), _random_unit(rng)
        result.append(case("slerp", f"random-array-{index}", q0, q1,
                           np.sort(rng.uniform(0.0, 1.0, 6)), comparison="quaternion_path",
                           about="random orientations, an array of t"))
    return result


def cases(seed: int | None = None) -> list[Case]:
    """All cases of the assignment, in the contract's function order.

    Parameters
    ----------
    seed : int or None
        Seed of the hidden random cases; ``None`` means the default seed.
    """
    every = _handpicked() + _random_cases(seed_or_default(seed))
    return in_contract_order(every, FUNCTIONS)
