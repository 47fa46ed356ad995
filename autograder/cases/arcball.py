"""Cases of the ``arcball`` assignment: quaternion algebra, conversions and the arcball.

The hand-picked cases are the lecture's examples (i j = k, the x-roll of π) and the places naive
code breaks: half turns (``matrix_to_quat`` from the trace alone), tiny angles (axis–angle by
``acos``), ``q`` against ``-q``, a zero axis, opposite directions in ``rotation_between``, and
pixels on and outside the arcball's rim.
"""

from __future__ import annotations

import math

import numpy as np

from . import Case, case, in_contract_order, seed_or_default

__all__ = ["FUNCTIONS", "PARAMETERS", "cases"]

FUNCTIONS: dict[str, float] = {
    "quat_multiply": 1.0,
    "quat_conjugate": 1.0,
    "quat_from_axis_angle": 1.0,
    "quat_to_axis_angle": 2.0,
    "quat_to_matrix": 2.0,
    "matrix_to_quat": 2.0,
    "quat_rotate": 1.0,
    "rotate_axis_angle": 1.0,
    "rotation_between": 2.0,
    "arcball_point": 2.0,
    "arcball_quat": 1.0,
    "arcball_update": 2.0,
}

PARAMETERS: dict[str, tuple[str, ...]] = {
    "quat_multiply": ("q1", "q2"),
    "quat_conjugate": ("q",),
    "quat_from_axis_angle": ("axis", "angle"),
    "quat_to_axis_angle": ("q",),
    "quat_to_matrix": ("q",),
    "matrix_to_quat": ("R",),
    "quat_rotate": ("q", "v"),
    "rotate_axis_angle": ("v", "axis", "angle"),
    "rotation_between": ("u", "v"),
    "arcball_point": ("x", "y", "width", "height"),
    "arcball_quat": ("p0", "p1"),
    "arcball_update": ("q_down", "start", "current", "width", "height"),
}

HALF = math.pi / 2
I, J, K, ONE = (1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)


def _quat(axis, angle) -> list[float]:
    """The unit quaternion of ``angle`` about ``axis``, scalar last (built here, for inputs)."""
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    return [*(math.sin(angle / 2) * n), math.cos(angle / 2)]


def _matrix(axis, angle) -> np.ndarray:
    """Rodrigues' matrix of ``angle`` about ``axis`` (built here, for inputs)."""
    n = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    cross = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


GENERIC = _quat((1.0, 2.0, 2.0), 0.8)
OTHER = _quat((-0.5, 0.3, 1.0), 2.1)


def _algebra_cases() -> list[Case]:
    signed = "quaternion_signed"
    result = [
        case("quat_multiply", "i-times-j", I, J, visible=True, comparison=signed,
             about="i j = k (Hamilton)"),
        case("quat_multiply", "j-times-i", J, I, visible=True, comparison=signed, about="j i = −k"),
        case("quat_multiply", "identity-left", ONE, GENERIC, comparison=signed,
             about="1 q = q"),
        case("quat_multiply", "generic", GENERIC, OTHER, comparison=signed,
             about="two general turns"),
        case("quat_multiply", "generic-swapped", OTHER, GENERIC, comparison=signed,
             about="the same in the other order"),
        case("quat_multiply", "i-squared", I, I, comparison=signed, about="i² = −1"),
        case("quat_multiply", "bad-shape", (1.0, 0.0, 0.0), J, raises="ValueError",
             about="three numbers are not a quaternion"),
        case("quat_conjugate", "generic", GENERIC, visible=True, comparison=signed,
             about="the vector part negated"),
        case("quat_conjugate", "identity", ONE, comparison=signed, about="1* = 1"),
        case("quat_conjugate", "list-input", [0.5, -0.5, 0.5, 0.5], comparison=signed,
             about="a list in, an array out"),
        case("quat_conjugate", "bad-shape", (1.0, 2.0, 3.0), raises="ValueError",
             about="three numbers are not a quaternion"),
    ]
    axis_angles = [
        ("x-quarter", (1.0, 0.0, 0.0), HALF, True, "90° about x"),
        ("x-roll-pi", (1.0, 0.0, 0.0), math.pi, True, "the slide's x-roll of π"),
        ("long-axis", (0.0, 0.0, 2.0), 1.0, False, "an axis of length 2 is normalised"),
        ("zero-angle", (0.0, 1.0, 0.0), 0.0, False, "no turn"),
        ("negative-angle", (1.0, 1.0, 0.0), -0.6, False, "a negative angle"),
        ("more-than-pi", (0.0, 1.0, 0.0), 4.0, False, "past a half turn: w < 0"),
    ]
    for label, axis, angle, visible, about in axis_angles:
        result.append(case("quat_from_axis_angle", label, axis, angle, visible=visible,
                           comparison=signed, about=about))
    result.append(case("quat_from_axis_angle", "zero-axis", (0.0, 0.0, 0.0), 1.0,
                       raises="ValueError", about="a zero axis has no direction"))
    return result


def _conversion_cases() -> list[Case]:
    result = []
    to_axis_angle = [
        ("x-quarter", _quat((1.0, 0.0, 0.0), HALF), True, {}, "90° about x"),
        ("identity", ONE, True, {}, "the identity: angle 0, any axis"),
        ("minus-identity", (0.0, 0.0, 0.0, -1.0), False, {}, "−1 is the identity too"),
        ("half-turn", I, False, {}, "a half turn: axis up to sign"),
        ("negative-w", [-c for c in _quat((0.0, 0.0, 1.0), 0.4)], False, {},
         "−q: the angle stays in [0, π]"),
        ("tiny-angle", _quat((0.0, 0.6, 0.8), 1e-10), False, {"atol": 1e-20, "rtol": 1e-6},
         "a tiny angle, accurate (atan2, not acos)"),
        ("generic", GENERIC, False, {}, "a general turn"),
    ]
    for label, q, visible, tolerance, about in to_axis_angle:
        result.append(case("quat_to_axis_angle", label, q, visible=visible,
                           comparison="axis_angle", tolerance=tolerance, about=about))
    to_matrix = [
        ("x-quarter", _quat((1.0, 0.0, 0.0), HALF), True, "90° about x"),
        ("identity", ONE, False, "the identity"),
        ("z-half-turn", K, False, "a half turn about z"),
        ("generic", GENERIC, False, "a general turn"),
        ("minus-q", [-c for c in GENERIC], False, "−q gives the same matrix"),
    ]
    for label, q, visible, about in to_matrix:
        result.append(case("quat_to_matrix", label, q, visible=visible,
                           comparison="rotation_matrix", about=about))
    from_matrix = [
        ("x-quarter", _matrix((1.0, 0.0, 0.0), HALF), True, "90° about x"),
        ("identity", np.eye(3), False, "the identity"),
        ("half-turn-x", np.diag([1.0, -1.0, -1.0]), True, "a half turn about x: trace −1"),
        ("half-turn-y", np.diag([-1.0, 1.0, -1.0]), False, "a half turn about y"),
        ("half-turn-z", np.diag([-1.0, -1.0, 1.0]), False, "a half turn about z"),
        ("half-turn-diagonal", _matrix((1.0, 1.0, 0.0), math.pi), False,
         "a half turn about (1, 1, 0)"),
        ("half-turn-skew", _matrix((1.0, 2.0, 3.0), math.pi), False,
         "a half turn about (1, 2, 3)"),
        ("near-half-turn", _matrix((0.0, 1.0, 1.0), math.pi - 1e-6), False,
         "a hair short of a half turn"),
        ("generic", _matrix((1.0, 2.0, 2.0), 0.8), False, "a general turn"),
    ]
    for label, matrix, visible, about in from_matrix:
        result.append(case("matrix_to_quat", label, matrix, visible=visible,
                           comparison="quaternion", about=about))
    return result


def _vector_cases() -> list[Case]:
    result = [
        case("quat_rotate", "x-quarter-on-y", _quat((1.0, 0.0, 0.0), HALF), (0.0, 1.0, 0.0),
             visible=True, about="90° about x takes y to z"),
        case("quat_rotate", "identity", ONE, (1.0, 2.0, 3.0), about="no turn"),
        case("quat_rotate", "generic", GENERIC, (0.3, -1.0, 2.0), about="a general turn"),
        case("quat_rotate", "half-turn", J, (1.0, 1.0, 1.0), about="a half turn about y"),
        case("rotate_axis_angle", "z-quarter-on-x", (1.0, 0.0, 0.0), (0.0, 0.0, 1.0), HALF,
             visible=True, about="90° about z takes x to y"),
        case("rotate_axis_angle", "along-axis", (0.0, 0.0, 2.0), (0.0, 0.0, 1.0), 1.0,
             about="a vector along the axis stays"),
        case("rotate_axis_angle", "zero-angle", (1.0, 2.0, 3.0), (0.0, 1.0, 0.0), 0.0,
             about="no turn"),
        case("rotate_axis_angle", "generic", (0.3, -1.0, 2.0), (2.0, 1.0, -2.0), 2.2,
             about="a general turn (axis of length 3)"),
        case("rotate_axis_angle", "negative-angle", (1.0, 0.0, 0.0), (0.0, 0.0, 1.0), -HALF,
             about="−90° about z takes x to −y"),
        case("rotate_axis_angle", "zero-axis", (1.0, 0.0, 0.0), (0.0, 0.0, 0.0), 1.0,
             raises="ValueError", about="a zero axis has no direction"),
    ]
    between = [
        ("x-to-y", (1.0, 0.0, 0.0), (0.0, 2.0, 0.0), True, "a quarter turn about z"),
        ("same-direction", (1.0, 1.0, 0.0), (2.0, 2.0, 0.0), False, "no turn"),
        ("opposite", (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), True, "opposite: a half turn"),
        ("opposite-skew", (1.0, 2.0, 3.0), (-2.0, -4.0, -6.0), False,
         "opposite, off the axes"),
        ("nearly-opposite", (1.0, 0.0, 0.0), (-1.0, 1e-9, 0.0), False, "almost opposite"),
        ("generic", (0.3, -1.0, 2.0), (2.0, 1.0, 0.5), False, "general directions"),
    ]
    for label, u, v, visible, about in between:
        result.append(case("rotation_between", label, u, v, visible=visible,
                           comparison="shortest_arc", tolerance={"u": u, "v": v}, about=about))
    result.append(case("rotation_between", "zero-u", (0.0, 0.0, 0.0), (1.0, 0.0, 0.0),
                       raises="ValueError", about="a zero vector has no direction"))
    return result


def _arcball_cases() -> list[Case]:
    points = [
        ("centre", 100, 50, 200, 100, True, "the centre of the viewport"),
        ("upper-half", 100, 20, 200, 100, True, "above the centre (y counts down)"),
        ("inside", 130, 70, 200, 100, False, "inside the ball"),
        ("on-rim", 150, 50, 200, 100, False, "exactly on the rim"),
        ("outside-right", 200, 50, 200, 100, False, "right of the ball: on the rim"),
        ("outside-corner", 0, 0, 200, 100, False, "the top-left corner: outside"),
        ("tall-viewport", 60, 150, 120, 240, False, "taller than wide"),
        ("fractional", 33.5, 71.25, 160, 120, False, "a fractional pixel"),
    ]
    result = [case("arcball_point", label, x, y, w, h, visible=visible, about=about)
              for label, x, y, w, h, visible, about in points]
    z = (0.0, 0.0, 1.0)
    quats = [
        ("no-drag", z, z, True, "p0 = p1: no turn"),
        ("quarter-arc", z, (1.0, 0.0, 0.0), True, "a quarter arc: a half turn"),
        ("small-arc", z, (0.0, math.sin(0.3), math.cos(0.3)), False, "0.3 rad of arc"),
        ("generic", (0.6, 0.0, 0.8), (0.0, 0.6, 0.8), False, "a general drag"),
    ]
    result += [case("arcball_quat", label, p0, p1, visible=visible,
                    comparison="quaternion_signed", about=about)
               for label, p0, p1, visible, about in quats]
    updates = [
        ("drag-right", ONE, (100, 100), (150, 100), 200, 200, True,
         "from the centre to the right"),
        ("drag-up", ONE, (100, 100), (100, 60), 200, 200, True, "from the centre upwards"),
        ("no-drag", GENERIC, (80, 120), (80, 120), 200, 200, False, "no move: q_down"),
        ("from-orientation", GENERIC, (120, 90), (60, 140), 200, 200, False,
         "drag after an earlier turn"),
        ("beyond-rim", OTHER, (100, 50), (300, 20), 320, 100, False, "ending outside the ball"),
    ]
    result += [case("arcball_update", label, q, start, current, w, h, visible=visible,
                    comparison="quaternion", about=about)
               for label, q, start, current, w, h, visible, about in updates]
    return result


def _random_unit(rng: np.random.Generator, size: int) -> np.ndarray:
    vector = rng.normal(size=size)
    return vector / np.linalg.norm(vector)


def _random_cases(seed: int) -> list[Case]:
    rng = np.random.default_rng([seed, 3])
    result = []
    for index in range(3):
        q1, q2 = _random_unit(rng, 4), _random_unit(rng, 4)
        result.append(case("quat_multiply", f"random-{index}", q1, q2,
                           comparison="quaternion_signed", about="random quaternions"))
        result.append(case("quat_conjugate", f"random-{index}", q1,
                           comparison="quaternion_signed", about="a random quaternion"))
        axis, angle = rng.normal(size=3), rng.uniform(-math.pi, math.pi)
        result.append(case("quat_from_axis_angle", f"random-{index}", axis, angle,
                           comparison="quaternion_signed", about="a random axis and angle"))
        result.append(case("quat_to_axis_angle", f"random-{index}", q2, comparison="axis_angle",
                           about="a random quaternion"))
        result.append(case("quat_to_matrix", f"random-{index}", q1, comparison="rotation_matrix",
                           about="a random quaternion"))
        result.append(case("matrix_to_quat", f"random-{index}",
                           _matrix(rng.normal(size=3), rng.uniform(0.1, math.pi)),
                           comparison="quaternion", about="a random rotation"))
        result.append(case("quat_rotate", f"random-{index}", q2, rng.normal(size=3),
                           about="a random turn of a random vector"))
        result.append(case("rotate_axis_angle", f"random-{index}", rng.normal(size=3),
                           _random_unit(rng, 3), rng.uniform(-4.0, 4.0),
                           about="a random turn of a random vector"))
        u, v = rng.normal(size=3), rng.normal(size=3)
        result.append(case("rotation_between", f"random-{index}", u, v,
                           comparison="shortest_arc", tolerance={"u": u, "v": v},
                           about="random directions"))
        x, y = rng.uniform(0, 640), rng.uniform(0, 480)
        result.append(case("arcball_point", f"random-{index}", x, y, 640, 480,
                           about="a random pixel"))
        p0, p1 = _random_unit(rng, 3), _random_unit(rng, 3)
        p0[2], p1[2] = abs(p0[2]), abs(p1[2])
        result.append(case("arcball_quat", f"random-{index}", p0, p1,
                           comparison="quaternion_signed", about="a random drag"))
        start, current = rng.uniform(0, 400, 2), rng.uniform(0, 300, 2)
        result.append(case("arcball_update", f"random-{index}", _random_unit(rng, 4), start,
                           current, 400, 300, comparison="quaternion", about="a random drag"))
    return result


def cases(seed: int | None = None) -> list[Case]:
    """All cases of the assignment, in the contract's function order.

    Parameters
    ----------
    seed : int or None
        Seed of the hidden random cases; ``None`` means the default seed.
    """
    every = (_algebra_cases() + _conversion_cases() + _vector_cases() + _arcball_cases()
             + _random_cases(seed_or_default(seed)))
    return in_contract_order(every, FUNCTIONS)
