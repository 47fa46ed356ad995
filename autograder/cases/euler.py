"""Cases of the ``euler`` assignment: axis rotations, Euler angles, gimbal lock and the camera.

The hand-picked cases cover all six orders, gimbal lock at ±π/2 (and a hair away from it), half
turns, tiny angles, angles that must be folded into the contract's ranges, and the camera's bad
input (eye == target, up parallel to the view direction).
"""

from __future__ import annotations

import math

import numpy as np

from ..compare import euler_matrix
from . import Case, case, in_contract_order, seed_or_default

__all__ = ["FUNCTIONS", "PARAMETERS", "ORDERS", "cases"]

FUNCTIONS: dict[str, float] = {
    "rotation_x": 1.0,
    "rotation_y": 1.0,
    "rotation_z": 1.0,
    "euler_to_matrix": 2.0,
    "matrix_to_euler": 3.0,
    "is_gimbal_lock": 1.0,
    "look_at": 2.0,
    "orbit_eye": 2.0,
    "orthonormalize": 2.0,
}

PARAMETERS: dict[str, tuple[str, ...]] = {
    "rotation_x": ("theta",),
    "rotation_y": ("theta",),
    "rotation_z": ("theta",),
    "euler_to_matrix": ("angles", "order"),
    "matrix_to_euler": ("R", "order"),
    "is_gimbal_lock": ("angles", "order", "tol"),
    "look_at": ("eye", "target", "up"),
    "orbit_eye": ("eye", "target", "yaw", "pitch", "up"),
    "orthonormalize": ("R",),
}

ORDERS = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx")

HALF_PI = math.pi / 2


def _axis_cases() -> list[Case]:
    result = []
    angles = [
        ("quarter-turn", HALF_PI, True, "a quarter turn, counter-clockwise"),
        ("small", 0.3, True, "0.3 rad"),
        ("zero", 0.0, False, "no turn: the identity"),
        ("negative", -math.pi / 3, False, "a negative angle turns clockwise"),
        ("half-turn", math.pi, False, "a half turn"),
        ("tiny", 1e-9, False, "a tiny angle"),
        ("more-than-a-turn", 7.0, False, "more than a whole turn"),
        ("integer", 1, False, "an int angle"),
    ]
    for axis in "xyz":
        for label, theta, visible, about in angles:
            result.append(case(f"rotation_{axis}", label, theta, visible=visible,
                               comparison="rotation_matrix", about=about))
    return result


def _euler_to_matrix_cases() -> list[Case]:
    result = [case("euler_to_matrix", "default-order", (0.1, 0.2, 0.3), visible=True,
                   comparison="rotation_matrix", about="order left out: xyz")]
    for order in ORDERS:
        result.append(case("euler_to_matrix", f"{order}", (0.1, 0.2, 0.3), kwargs={"order": order},
                           visible=order == "zyx", comparison="rotation_matrix",
                           about=f"order {order}"))
        result.append(case("euler_to_matrix", f"{order}-gimbal-lock", (0.4, HALF_PI, -0.7),
                           kwargs={"order": order}, comparison="rotation_matrix",
                           about=f"order {order}, middle angle π/2"))
    result.append(case("euler_to_matrix", "half-turns", (math.pi, 0.0, math.pi),
                       comparison="rotation_matrix", about="the slide's two half turns"))
    result.append(case("euler_to_matrix", "bad-angles-shape", (0.1, 0.2), raises="ValueError",
                       about="two angles are refused"))
    return result


def _matrix_to_euler_cases() -> list[Case]:
    result = []
    triples = [
        ("generic", (0.1, 0.2, 0.3), {}, "a generic turn"),
        ("gimbal-lock-up", (0.4, HALF_PI, -0.7), {}, "middle angle +π/2: gimbal lock"),
        ("gimbal-lock-down", (-1.1, -HALF_PI, 0.5), {}, "middle angle −π/2: gimbal lock"),
        # A hair from the lock, good libraries trade ~1e-7 of accuracy for stability.
        ("near-gimbal-lock", (0.4, HALF_PI - 1e-7, -0.7), {"atol": 1e-6},
         "a hair from gimbal lock"),
        ("folded", (2.5, 2.0, -3.0), {}, "middle angle beyond π/2: angles folded into range"),
    ]
    for order in ORDERS:
        # Rounded to 12 decimals, cos(π/2)'s 6e-17 becomes an exact 0, as in a matrix a viewer
        # builds from a locked gimbal: there atan2(0, 0) breaks a decomposition that ignores lock.
        result.append(case(
            "matrix_to_euler", f"{order}-gimbal-lock-exact-zeros",
            np.round(euler_matrix((0.4, HALF_PI, -0.7), order), 12), kwargs={"order": order},
            comparison="euler", tolerance={"order": order},
            about=f"order {order}: locked, its zeros exact"))
        for label, angles, tolerance, about in triples:
            result.append(case(
                "matrix_to_euler", f"{order}-{label}", euler_matrix(angles, order),
                kwargs={"order": order}, comparison="euler",
                tolerance={"order": order, **tolerance},
                visible=(order, label) in (("xyz", "generic"), ("xyz", "gimbal-lock-up")),
                about=f"order {order}: {about}"))
    result.append(case("matrix_to_euler", "identity", np.eye(3), comparison="euler",
                       tolerance={"order": "xyz"}, about="the identity"))
    result.append(case("matrix_to_euler", "half-turn-x", np.diag([1.0, -1.0, -1.0]),
                       comparison="euler", tolerance={"order": "xyz"},
                       about="a half turn about x"))
    result.append(case("matrix_to_euler", "bad-matrix-shape", np.eye(2), raises="ValueError",
                       about="a 2×2 matrix is refused"))
    return result


def _gimbal_lock_cases() -> list[Case]:
    checks = [
        ("locked-up", (0.3, HALF_PI, 1.0), {}, True, "middle angle π/2"),
        ("free", (0.3, 1.5, 1.0), {}, True, "middle angle 1.5: not locked"),
        ("locked-down", (0.3, -HALF_PI, 1.0), {}, False, "middle angle −π/2"),
        ("locked-mod-pi", (0.0, 3 * HALF_PI, 0.0), {}, False, "3π/2 is −π/2 (mod 2π)"),
        ("within-tol", (0.0, HALF_PI + 1e-7, 0.0), {}, False, "10⁻⁷ from π/2"),
        ("beyond-tol", (0.0, HALF_PI + 1e-5, 0.0), {}, False, "10⁻⁵ from π/2"),
        ("first-angle-locked-only", (HALF_PI, 0.2, 0.0), {}, False,
         "only the middle angle matters"),
        ("wide-tol", (0.0, HALF_PI - 0.05, 0.0), {"tol": 0.1}, False, "tol given"),
        ("other-order", (0.0, -HALF_PI, 0.4), {"order": "zyx"}, False, "order zyx"),
        ("zero", (0.0, 0.0, 0.0), {}, False, "no turn"),
    ]
    result = [case("is_gimbal_lock", label, angles, kwargs=kwargs, visible=visible,
                   comparison="bool", about=about)
              for label, angles, kwargs, visible, about in checks]
    result.append(case("is_gimbal_lock", "bad-angles-shape", (0.0, 1.0), raises="ValueError",
                       about="two angles are refused"))
    return result


def _camera_cases() -> list[Case]:
    looks = [
        ("down-minus-z", (0.0, 0.0, 5.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), True,
         "the default camera, 5 back"),
        ("from-the-side", (4.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.0), False,
         "looking along −x"),
        ("oblique", (1.0, 2.0, 3.0), (-1.0, 0.5, 0.0), (0.0, 1.0, 0.0), False, "a general view"),
        ("long-up", (0.0, 3.0, 4.0), (0.0, 0.0, 0.0), (0.0, 5.0, 0.0), False,
         "up of length 5"),
        ("z-up", (3.0, 3.0, 2.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0), False, "z pointing up"),
    ]
    result = [case("look_at", label, eye, target, up, visible=visible, about=about)
              for label, eye, target, up, visible, about in looks]
    result.append(case("look_at", "eye-equals-target", (1.0, 2.0, 3.0), (1.0, 2.0, 3.0),
                       (0.0, 1.0, 0.0), raises="ValueError", about="no view direction"))
    result.append(case("look_at", "up-parallel", (0.0, 5.0, 0.0), (0.0, 0.0, 0.0),
                       (0.0, 1.0, 0.0), raises="ValueError", about="up along the view direction"))
    orbits = [
        ("yaw-quarter", (0.0, 0.0, 5.0), (0.0, 0.0, 0.0), HALF_PI, 0.0, {}, True,
         "a quarter turn about +y"),
        ("pitch-up", (0.0, 0.0, 5.0), (0.0, 0.0, 0.0), 0.0, 0.4, {}, True,
         "pitch about the right axis"),
        ("yaw-then-pitch", (1.0, 2.0, 3.0), (0.0, 0.5, -1.0), 0.7, -0.3, {}, False,
         "both turns, target off the origin"),
        ("negative-yaw", (2.0, 1.0, 0.0), (0.0, 0.0, 0.0), -1.2, 0.2, {}, False,
         "a clockwise yaw"),
        ("z-up", (3.0, 0.0, 1.0), (0.0, 0.0, 0.0), 0.5, 0.25, {"up": (0.0, 0.0, 1.0)}, False,
         "up given as +z"),
    ]
    for label, eye, target, yaw, pitch, kwargs, visible, about in orbits:
        result.append(case("orbit_eye", label, eye, target, yaw, pitch, kwargs=kwargs,
                           visible=visible, about=about))
    result.append(case("orbit_eye", "view-parallel-to-up", (0.0, 4.0, 0.0), (0.0, 0.0, 0.0),
                       0.3, 0.1, raises="ValueError", about="target − eye along up"))
    return result


def _orthonormalize_cases() -> list[Case]:
    drifted = euler_matrix((0.3, -0.2, 0.9), "xyz") + 0.01 * np.array(
        [[0.3, -0.1, 0.2], [0.05, 0.2, -0.3], [-0.2, 0.1, 0.1]])
    checks = [
        ("identity", np.eye(3), True, "already orthonormal"),
        ("scaled-columns", [[2.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]], True,
         "the first column keeps its direction"),
        ("drifted-rotation", drifted, False, "a rotation that drifted"),
        ("rotation", euler_matrix((1.0, 0.5, -2.0), "zyx"), False, "a rotation stays itself"),
        ("left-handed", np.diag([1.0, 1.0, -1.0]), False, "determinant −1 comes back +1"),
    ]
    result = [case("orthonormalize", label, matrix, visible=visible, comparison="rotation_matrix",
                   about=about) for label, matrix, visible, about in checks]
    result.append(case("orthonormalize", "bad-shape", [[1.0, 0.0], [0.0, 1.0]],
                       raises="ValueError", about="a 2×2 matrix is refused"))
    return result


def _random_cases(seed: int) -> list[Case]:
    rng = np.random.default_rng([seed, 2])
    result = []
    for axis in "xyz":
        for index in range(3):
            result.append(case(f"rotation_{axis}", f"random-{index}", rng.uniform(-4.0, 4.0),
                               comparison="rotation_matrix", about="a random angle"))
    for order in ORDERS:
        angles = rng.uniform([-math.pi, -HALF_PI, -math.pi], [math.pi, HALF_PI, math.pi])
        result.append(case("euler_to_matrix", f"random-{order}", angles, kwargs={"order": order},
                           comparison="rotation_matrix", about=f"random angles, order {order}"))
        for index in range(2):
            angles = rng.uniform(-math.pi, math.pi, 3)
            result.append(case("matrix_to_euler", f"random-{order}-{index}",
                               euler_matrix(angles, order), kwargs={"order": order},
                               comparison="euler", tolerance={"order": order},
                               about=f"a random turn, order {order}"))
    for index in range(3):
        eye = rng.uniform(-5.0, 5.0, 3)
        target = rng.uniform(-1.0, 1.0, 3)
        result.append(case("look_at", f"random-{index}", eye, target, (0.0, 1.0, 0.0),
                           about="a random camera"))
        yaw, pitch = rng.uniform(-math.pi, math.pi), rng.uniform(-1.0, 1.0)
        result.append(case("orbit_eye", f"random-{index}", eye, target, yaw, pitch,
                           about="a random orbit"))
        rotation = euler_matrix(rng.uniform(-math.pi, math.pi, 3), "xyz")
        result.append(case("orthonormalize", f"random-{index}",
                           rotation + rng.normal(0.0, 0.02, (3, 3)),
                           comparison="rotation_matrix", about="a random drifted rotation"))
    return result


def cases(seed: int | None = None) -> list[Case]:
    """All cases of the assignment, in the contract's function order.

    Parameters
    ----------
    seed : int or None
        Seed of the hidden random cases; ``None`` means the default seed.
    """
    every = (_axis_cases() + _euler_to_matrix_cases() + _matrix_to_euler_cases()
             + _gimbal_lock_cases() + _camera_cases() + _orthonormalize_cases()
             + _random_cases(seed_or_default(seed)))
    return in_contract_order(every, FUNCTIONS)
