"""Comparisons that know the mathematics: one answer against the expected one.

Every check is layered the way a reader would check by hand (PrairieLearn's order): is there a
value at all, is it the right kind of thing, the right shape, numbers, finite — and only then
are the values close, with the absolute and relative tolerances stated per case. Where the
contract allows several right answers the comparison accepts all of them: ``q`` and ``-q`` are
one rotation, Euler angles are judged through their matrix and ranges, a clipped polygon is a
region with an orientation (any start vertex, repeats, bridges), and a segment that only touches
the window may be ``None`` or that point twice.

The grader, the student-side check and the tests all use :func:`compare`. It never raises: a
string, a dict or a NaN gives a failed :class:`Verdict` whose message says what was wrong.

This module ships to students, so it imports NumPy and the standard library only.

Examples
--------
>>> compare("quaternion", [0, 0, 0, 1], [0, 0, 0, -1]).ok
True
>>> compare("array", [1.0, 2.0, 3.0], [1.0, 2.0]).message
'expected shape (3,), got shape (2,)'
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from .conventions import DEFAULT_TOLERANCE

__all__ = [
    "COMPARISONS",
    "DEFAULT_TOLERANCE",
    "Raised",
    "UNPREDICTABLE",
    "Verdict",
    "compare",
    "same",
]


#: Stands for "any answer, right or wrong" in a misconception model's output: the misconception
#: fails here, but in a way that depends on rounding (NaN, a wrong matrix, a blow-up).
UNPREDICTABLE = "<unpredictable>"


@dataclass
class Verdict:
    """The outcome of one comparison.

    Attributes
    ----------
    ok : bool
        Whether the returned value is accepted.
    message : str
        What was wrong, in a sentence a student understands; ``""`` when ``ok``.
    error : float or None
        Size of the error where it is a number (largest absolute difference, an angle in
        radians, an area), else ``None``.
    """

    ok: bool
    message: str = ""
    error: float | None = None


@dataclass(frozen=True)
class Raised:
    """Stands for a call that raised instead of returning.

    Attributes
    ----------
    name : str
        The exception's class name, e.g. ``"ValueError"``.
    message : str
        Its message.
    """

    name: str
    message: str = ""


class _Failed(Exception):
    """Carries a failed verdict out of the layered checks."""

    def __init__(self, message: str, error: float | None = None):
        super().__init__(message)
        self.verdict = Verdict(False, message, error)


# --------------------------------------------------------------------------- describing values


def _fmt(value: Any, digits: int = 6) -> str:
    """A short, readable rendering of a value for a message (``digits`` after the point)."""
    if isinstance(value, np.ndarray) or (
        isinstance(value, (list, tuple)) and value and all(_is_real(v) for v in value)
    ):
        try:
            array = np.asarray(value)
            if array.dtype.kind != "c":   # complex stays complex: its imaginary part shows
                array = array.astype(float)
            if array.size > CACHED_ELEMENTS:
                return _array_line(array, digits)
            # The same expected values (and right answers) are written again for every
            # submission: the text of a small array is kept per value, digits and NumPy's
            # print options.
            options = repr(sorted(np.get_printoptions().items(), key=lambda item: item[0]))
            return _cached_array_line(array.tobytes(), array.dtype.str, array.shape, digits,
                                      options)
        except (TypeError, ValueError):
            pass
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


#: Arrays of at most this many elements have their text cached (vectors, matrices, polygons).
CACHED_ELEMENTS = 64


def _array_line(array: np.ndarray, digits: int) -> str:
    """``np.array2string`` of ``array`` on one line (see :func:`_fmt`)."""
    text = np.array2string(array, precision=digits, suppress_small=True, separator=", ",
                           max_line_width=10_000)
    return text.replace("\n", "")


@functools.lru_cache(maxsize=4096)
def _cached_array_line(data: bytes, dtype: str, shape: tuple, digits: int, options: str) -> str:
    """:func:`_array_line` of the array ``data`` holds; ``options`` (NumPy's print options as
    text) is part of the key only."""
    return _array_line(np.frombuffer(data, dtype=dtype).reshape(shape), digits)


def _fmt_both(expected: Any, returned: Any) -> tuple[str, str]:
    """``expected`` and ``returned`` rendered with as many digits as it takes to tell them apart.

    Six digits are enough for most wrong answers; a float32 answer is off in the eighth digit and
    would otherwise print as the expected value itself ("expected [1., 2.], got [1., 2.]").
    """
    digits = _digits(expected, returned)
    return _fmt(expected, digits), _fmt(returned, digits)


def _digits(expected: Any, returned: Any) -> int:
    """The fewest digits (of 6, 9, 12, 17) at which the two values print differently."""
    try:
        want = np.asarray(expected, dtype=float)
        got = np.asarray(returned, dtype=float)
    except (TypeError, ValueError):
        want = got = None
    for digits in (6, 9, 12):
        if want is not None and want.shape == got.shape:
            # Rounded values, not text: −0 and a tiny −4e-9 print as "-0." yet round to 0.
            if not np.array_equal(np.round(want, digits), np.round(got, digits)):
                return digits
        elif _fmt(expected, digits) != _fmt(returned, digits):
            return digits
    return 17


def _kind_of(value: Any) -> str:
    """What a value is, in words: "None", "a str", "an array of shape (3,)"."""
    if value is None:
        return "None"
    if isinstance(value, Raised):
        return f"an exception ({value.name})"
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    name = type(value).__name__
    article = "an" if name[:1] in "aeiou" else "a"
    return f"{article} {name}"


def _is_real(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


# --------------------------------------------------------------------------- layered checks


def _present(returned: Any, what: str) -> None:
    """Layer 1: there is a value, not an exception or None."""
    if isinstance(returned, Raised):
        detail = f": {returned.message}" if returned.message else ""
        raise _Failed(f"raised {returned.name}{detail}")
    if returned is None:
        raise _Failed(f"returned None, expected {what}")
    if isinstance(returned, str) and returned == UNPREDICTABLE:
        raise _Failed("gave no definite answer")


def _numbers(returned: Any, what: str) -> np.ndarray:
    """Layers 1-3: a value that reads as an array of real numbers (not str, dict, bool, complex)."""
    _present(returned, what)
    if isinstance(returned, (str, bytes, dict, set, frozenset)):
        raise _Failed(f"expected {what}, got {_kind_of(returned)}: {_fmt(returned)}")
    try:
        array = np.asarray(returned)
    except (TypeError, ValueError, OverflowError):
        raise _Failed(f"expected {what}, got {_kind_of(returned)} that is not an array of numbers")
    kind = array.dtype.kind
    if kind == "b":
        raise _Failed(f"expected {what}, got booleans: {_fmt(returned)}")
    if kind == "c":
        raise _Failed(f"expected {what}, got complex numbers: {_fmt(returned)}")
    if kind == "O":
        try:
            array = array.astype(float)
        except (TypeError, ValueError):
            raise _Failed(
                f"expected {what}, got {_kind_of(returned)} holding something that is not a number"
            )
    elif kind not in "iuf":
        raise _Failed(f"expected {what}, got {_kind_of(returned)} of {array.dtype} values")
    return array.astype(float)


def _shaped(returned: Any, shape: tuple, what: str) -> np.ndarray:
    """Layers 1-4: numbers of the expected shape."""
    array = _numbers(returned, what)
    if array.shape != tuple(shape):
        raise _Failed(f"expected shape {tuple(shape)}, got shape {array.shape}")
    return array


def _finite(array: np.ndarray) -> None:
    """Layer 5: no NaN or infinity."""
    if not np.all(np.isfinite(array)):
        bad = "NaN" if np.any(np.isnan(array)) else "infinity"
        raise _Failed(f"contains {bad}: {_fmt(array)}")


def _tolerance(options: dict) -> tuple[float, float]:
    atol = float(options.get("atol", DEFAULT_TOLERANCE["atol"]))
    rtol = float(options.get("rtol", DEFAULT_TOLERANCE["rtol"]))
    return atol, rtol


def _within(expected: np.ndarray, returned: np.ndarray, atol: float, rtol: float):
    """Whether every entry is within ``atol + rtol * |expected|``; and the largest difference."""
    difference = np.abs(returned - expected)
    error = float(difference.max()) if difference.size else 0.0
    return bool(np.all(difference <= atol + rtol * np.abs(expected))), error


def _values(expected: np.ndarray, returned: np.ndarray, atol: float, rtol: float) -> float:
    """Layer 6: the values, within the stated tolerances; returns the error."""
    ok, error = _within(expected, returned, atol, rtol)
    if not ok:
        want, got = _fmt_both(expected, returned)
        raise _Failed(
            f"off by {error:.3g} (allowed {atol:g} + {rtol:g}·|expected|): "
            f"expected {want}, got {got}",
            error,
        )
    return error


# --------------------------------------------------------------------------- plain kinds


def _array(expected, returned, **options) -> Verdict:
    want = np.asarray(expected, dtype=float)
    got = _shaped(returned, want.shape, f"an array of shape {want.shape}")
    _finite(got)
    return Verdict(True, "", _values(want, got, *_tolerance(options)))


def _scalar(expected, returned, **options) -> Verdict:
    if isinstance(returned, (bool, np.bool_)):
        raise _Failed(f"expected a number, got a bool ({returned})")
    got = _numbers(returned, "a number")
    if got.shape != ():
        raise _Failed(f"expected a single number, got an array of shape {got.shape}")
    _finite(got)
    return Verdict(True, "", _values(np.asarray(float(expected)), got, *_tolerance(options)))


def _int(expected, returned, **options) -> Verdict:
    _present(returned, "an int")
    if isinstance(returned, (bool, np.bool_)) or not isinstance(returned, (int, np.integer)):
        if isinstance(returned, np.ndarray) and returned.shape == () and returned.dtype.kind in "iu":
            returned = int(returned)
        else:
            raise _Failed(f"expected an int, got {_kind_of(returned)}: {_fmt(returned)}")
    want, got = int(expected), int(returned)
    if got != want:
        bits = f" ({got:04b})" if 0 <= got < 16 else ""
        raise _Failed(f"expected {want} ({want:04b}), got {got}{bits}", float(abs(got - want)))
    return Verdict(True, "", 0.0)


def _bool(expected, returned, **options) -> Verdict:
    _present(returned, "True or False")
    if isinstance(returned, np.ndarray) and returned.shape == () and returned.dtype.kind == "b":
        returned = bool(returned)
    if not isinstance(returned, (bool, np.bool_)):
        raise _Failed(f"expected True or False, got {_kind_of(returned)}: {_fmt(returned)}")
    if bool(returned) != bool(expected):
        raise _Failed(f"expected {bool(expected)}, got {bool(returned)}")
    return Verdict(True, "", None)


def _raises(expected, returned, **options) -> Verdict:
    """The call must raise the named exception (``expected``, e.g. ``"ValueError"``)."""
    name = str(expected or options.get("raises") or "ValueError")
    if isinstance(returned, Raised):
        if returned.name == name:
            return Verdict(True, "", None)
        raise _Failed(f"expected {name} for this bad input, but it raised {returned.name}")
    raise _Failed(f"expected {name} for this bad input, but it returned {_fmt(returned)}")


# --------------------------------------------------------------------------- rotations


def _rotation_angle_between_quaternions(a: np.ndarray, b: np.ndarray) -> float | None:
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na == 0 or nb == 0:
        return None
    dot = min(1.0, abs(float(np.dot(a / na, b / nb))))
    return 2.0 * math.acos(dot)


def _quaternion_message(want: np.ndarray, got: np.ndarray, error: float, tolerance: str) -> str:
    # Enough digits to tell the returned value from the nearer of q and −q.
    near = -want if np.abs(got + want).max() < np.abs(got - want).max() else want
    digits = _digits(near, got)
    parts = [f"off by {error:.3g} ({tolerance}): expected ±{_fmt(want, digits)}, "
             f"got {_fmt(got, digits)}"]
    norm = float(np.linalg.norm(got))
    if abs(norm - 1.0) > 1e-6:
        parts.append(f"its norm is {norm:.6g}, not 1")
    angle = _rotation_angle_between_quaternions(want, got)
    if angle is not None and angle > 1e-9:
        parts.append(f"as rotations they differ by {angle:.3g} rad ({math.degrees(angle):.3g}°)")
    return "; ".join(parts)


def _quaternion(expected, returned, *, either_sign: bool = True, note: str = "",
                **options) -> Verdict:
    """q up to its sign (or exactly, without ``either_sign``). ``note`` says why the case's
    tolerance is what it is; a failure message ends with it."""
    want = np.asarray(expected, dtype=float)
    got = _shaped(returned, (4,), "a quaternion: an array of shape (4,), [x, y, z, w]")
    _finite(got)
    atol, rtol = _tolerance(options)
    ok, error = _within(want, got, atol, rtol)
    if not ok and either_sign:
        ok_flipped, error_flipped = _within(-want, got, atol, rtol)
        ok, error = ok_flipped, min(error, error_flipped)
    if not ok:
        allowed = f"allowed {atol:g} + {rtol:g}·|expected|"
        message = _quaternion_message(want, got, error, allowed)
        if not either_sign:
            message = message.replace("±", "", 1)
            if _within(-want, got, atol, rtol)[0]:
                message = f"returned −q where exactly q is asked for: expected {_fmt(want)}"
        if note:
            message = f"{message} ({note})"
        raise _Failed(message, error)
    return Verdict(True, "", error)


def _quaternion_signed(expected, returned, *, any_axis: bool = False, **options) -> Verdict:
    """Exactly q, not −q. With ``any_axis`` (a power of q = −1, which has no axis), any unit
    axis is right: only ``w`` and the length of the vector part are compared."""
    if not any_axis:
        return _quaternion(expected, returned, either_sign=False, **options)
    want = np.asarray(expected, dtype=float)
    got = _shaped(returned, (4,), "a quaternion: an array of shape (4,), [x, y, z, w]")
    _finite(got)
    atol, rtol = _tolerance(options)
    ok, error = _within(np.array([np.linalg.norm(want[:3]), want[3]]),
                        np.array([np.linalg.norm(got[:3]), got[3]]), atol, rtol)
    if not ok:
        raise _Failed(f"off by {error:.3g}: expected (sin(tφ) n, cos(tφ)) = w {want[3]:.9g} "
                      f"with |v| {np.linalg.norm(want[:3]):.9g} for any unit axis n, got "
                      f"{_fmt(got)}", error)
    return Verdict(True, "", error)


def _quaternion_path(expected, returned, **options) -> Verdict:
    """Rows of quaternions (slerp at an array of t), each row up to its sign."""
    want = np.asarray(expected, dtype=float)
    got = _shaped(returned, want.shape, f"an array of shape {want.shape}, one quaternion per t")
    _finite(got)
    atol, rtol = _tolerance(options)
    worst, worst_row = 0.0, None
    for row, (w, g) in enumerate(zip(want, got)):
        ok_plus, err_plus = _within(w, g, atol, rtol)
        ok_minus, err_minus = _within(-w, g, atol, rtol)
        error = min(err_plus, err_minus)
        if not (ok_plus or ok_minus) and (worst_row is None or error > worst):
            worst, worst_row = error, row
        elif worst_row is None:
            worst = max(worst, error)
    if worst_row is not None:
        message = _quaternion_message(want[worst_row], got[worst_row], worst,
                                      f"allowed {atol:g} + {rtol:g}·|expected|")
        raise _Failed(f"row {worst_row} (t number {worst_row + 1}) is {message}", worst)
    return Verdict(True, "", worst)


def _shortest_arc(expected, returned, *, u=None, v=None, **options) -> Verdict:
    """rotation_between's answer: a unit quaternion turning u's direction onto v's, shortest way.

    For opposite directions every half turn about an axis perpendicular to u is right, so the
    answer is judged by what it does (and its angle), not against one expected quaternion.
    """
    got = _shaped(returned, (4,), "a quaternion: an array of shape (4,), [x, y, z, w]")
    _finite(got)
    atol, rtol = _tolerance(options)
    norm = float(np.linalg.norm(got))
    if abs(norm - 1.0) > atol + rtol:
        raise _Failed(f"not a unit quaternion: its norm is {norm:.6g}", abs(norm - 1.0))
    if u is None or v is None:
        return _quaternion(expected, got, **options)
    u_hat = np.asarray(u, dtype=float) / np.linalg.norm(u)
    v_hat = np.asarray(v, dtype=float) / np.linalg.norm(v)
    from scipy.spatial.transform import Rotation

    turned = Rotation.from_quat(got).apply(u_hat)
    miss = float(np.abs(turned - v_hat).max())
    if miss > atol + rtol:
        raise _Failed(
            f"it turns u onto {_fmt(turned)}, not onto v's direction {_fmt(v_hat)} "
            f"(off by {miss:.3g})", miss)
    want_angle = math.atan2(np.linalg.norm(np.cross(u_hat, v_hat)), float(np.dot(u_hat, v_hat)))
    got_angle = 2.0 * math.atan2(float(np.linalg.norm(got[:3])), abs(float(got[3])))
    if abs(got_angle - want_angle) > atol + rtol * want_angle + 1e-7:
        raise _Failed(
            f"it turns by {got_angle:.6g} rad, but the shortest arc is {want_angle:.6g} rad",
            abs(got_angle - want_angle))
    return Verdict(True, "", miss)


def _rotation_matrix(expected, returned, **options) -> Verdict:
    want = np.asarray(expected, dtype=float)
    got = _shaped(returned, want.shape, f"a matrix of shape {want.shape}")
    _finite(got)
    atol, rtol = _tolerance(options)
    ok, error = _within(want, got, atol, rtol)
    if ok:
        return Verdict(True, "", error)
    shown, returned_text = _fmt_both(want, got)
    parts = [f"off by {error:.3g} (allowed {atol:g} + {rtol:g}·|expected|): "
             f"expected {shown}, got {returned_text}"]
    if got.shape == (3, 3):
        drift = float(np.abs(got.T @ got - np.eye(3)).max())
        if drift > 1e-6:
            parts.append(f"it is not a rotation (RᵀR differs from I by {drift:.3g})")
        elif np.linalg.det(got) < 0:
            parts.append("it is a reflection (determinant −1), not a rotation")
        else:
            cosine = (np.trace(want.T @ got) - 1.0) / 2.0
            angle = math.acos(max(-1.0, min(1.0, cosine)))
            parts.append(f"as rotations they differ by {angle:.3g} rad ({math.degrees(angle):.3g}°)")
            if np.abs(got - want.T).max() <= atol + rtol:
                parts.append("it is the transpose of the expected matrix")
    raise _Failed("; ".join(parts), error)


def _euler(expected, returned, *, order: str = "xyz", validity: bool = True, **options) -> Verdict:
    got = _shaped(returned, (3,), "three angles: an array of shape (3,)")
    _finite(got)
    atol, rtol = _tolerance(options)
    if validity:
        slack = 1e-9
        if abs(got[1]) > math.pi / 2 + slack:
            raise _Failed(
                f"the middle angle {got[1]:.6g} is outside [−π/2, π/2]",
                float(abs(got[1]) - math.pi / 2),
            )
        for index in (0, 2):
            if abs(got[index]) > math.pi + slack:
                raise _Failed(
                    f"angle {index} ({got[index]:.6g}) is outside [−π, π]",
                    float(abs(got[index]) - math.pi),
                )
    # Angles are judged by the matrix they build (any valid decomposition at gimbal lock); the
    # matrices come from SciPy, which any student may call, never from a copy of the reference.
    from scipy.spatial.transform import Rotation

    if not (isinstance(order, str) and sorted(order) == ["x", "y", "z"]):
        raise _Failed(f"the case's order {order!r} is not an axis order")
    want_matrix = Rotation.from_euler(order, np.asarray(expected, dtype=float)).as_matrix()
    got_matrix = Rotation.from_euler(order, got).as_matrix()
    ok, error = _within(want_matrix, got_matrix, atol, rtol)
    if not ok:
        cosine = (np.trace(want_matrix.T @ got_matrix) - 1.0) / 2.0
        angle = math.acos(max(-1.0, min(1.0, cosine)))
        raise _Failed(
            f"euler_to_matrix(angles, {order!r}) is off by {error:.3g} from the expected matrix "
            f"(a turn of {angle:.3g} rad apart): expected angles like {_fmt(np.asarray(expected))}, "
            f"got {_fmt(got)}",
            error,
        )
    return Verdict(True, "", error)


def _axis_angle(expected, returned, *, validity: bool = True, **options) -> Verdict:
    """An ``(axis, angle)`` pair: angle 0 takes any axis, angle π takes the axis up to sign."""
    _present(returned, "a pair (axis, angle)")
    if not isinstance(returned, (tuple, list)) or len(returned) != 2:
        raise _Failed(f"expected a pair (axis, angle), got {_kind_of(returned)}: {_fmt(returned)}")
    want_axis = np.asarray(expected[0], dtype=float)
    want_angle = float(expected[1])
    got_axis = _shaped(returned[0], (3,), "an axis of shape (3,)")
    if isinstance(returned[1], (bool, np.bool_)):
        raise _Failed("expected the angle as a number, got a bool")
    got_angle = _numbers(returned[1], "the angle as a number")
    if got_angle.shape != ():
        raise _Failed(f"expected the angle as a single number, got shape {got_angle.shape}")
    got_angle = float(got_angle)
    _finite(np.append(got_axis, got_angle))
    atol, rtol = _tolerance(options)
    axis_atol = float(options.get("axis_atol", 1e-7))
    if validity:
        norm = float(np.linalg.norm(got_axis))
        if abs(norm - 1.0) > axis_atol:
            raise _Failed(f"the axis has length {norm:.6g}, not 1", abs(norm - 1.0))
        if not (-atol <= got_angle <= math.pi + atol):
            raise _Failed(f"the angle {got_angle:.6g} is outside [0, π]", None)
    angle_error = abs(got_angle - want_angle)
    if angle_error > atol + rtol * abs(want_angle):
        raise _Failed(
            f"the angle is off by {angle_error:.3g} rad: expected {want_angle:.9g}, "
            f"got {got_angle:.9g}",
            angle_error,
        )
    if want_angle <= atol:
        return Verdict(True, "", angle_error)
    axis_error = float(np.abs(got_axis - want_axis).max())
    if abs(math.pi - want_angle) <= atol:
        axis_error = min(axis_error, float(np.abs(got_axis + want_axis).max()))
    if axis_error > axis_atol:
        hint = ""
        if float(np.abs(got_axis + want_axis).max()) <= axis_atol:
            hint = " (the axis points the opposite way)"
        raise _Failed(
            f"the axis is off by {axis_error:.3g}{hint}: expected {_fmt(want_axis)}, "
            f"got {_fmt(got_axis)}",
            axis_error,
        )
    return Verdict(True, "", max(angle_error, axis_error))


# --------------------------------------------------------------------------- clipping


def _point(value: Any, what: str) -> np.ndarray:
    point = _shaped(value, (2,), what)
    _finite(point)
    return point


def _segment_or_none(expected, returned, *, touch=None, **options) -> Verdict:
    """clip_line's answer: ``None`` or ``(q0, q1)`` in the direction p0 → p1.

    ``touch``, when the case gives it, is the one point where the segment touches the window:
    then ``None`` and that point twice are both right.
    """
    atol, rtol = _tolerance(options)
    if isinstance(returned, Raised):
        _present(returned, "")
    if touch is not None:
        if returned is None:
            return Verdict(True, "", None)
        pair = _pair(returned)
        target = np.asarray(touch, dtype=float)
        error = max(_within(target, pair[0], atol, rtol)[1], _within(target, pair[1], atol, rtol)[1])
        if all(_within(target, q, atol, rtol)[0] for q in pair):
            return Verdict(True, "", error)
        raise _Failed(
            f"the segment only touches the window at {_fmt(target)}: expected None or that point "
            f"twice, got ({_fmt(pair[0])}, {_fmt(pair[1])})",
            error,
        )
    if expected is None:
        if returned is None:
            return Verdict(True, "", None)
        pair = _pair(returned)
        raise _Failed(
            f"expected None (no part of the segment is visible), got ({_fmt(pair[0])}, "
            f"{_fmt(pair[1])})"
        )
    want = [np.asarray(q, dtype=float) for q in expected]
    if returned is None:
        raise _Failed(
            f"returned None, but part of the segment is visible: expected "
            f"({_fmt(want[0])}, {_fmt(want[1])})"
        )
    pair = _pair(returned)
    ok0, err0 = _within(want[0], pair[0], atol, rtol)
    ok1, err1 = _within(want[1], pair[1], atol, rtol)
    if ok0 and ok1:
        return Verdict(True, "", max(err0, err1))
    error = max(err0, err1)
    if _within(want[0], pair[1], atol, rtol)[0] and _within(want[1], pair[0], atol, rtol)[0]:
        raise _Failed(
            f"the visible part runs the wrong way: expected ({_fmt(want[0])}, {_fmt(want[1])}) "
            f"from p0 towards p1, got it from p1 towards p0",
            error,
        )
    digits = _digits(np.array(want), np.array(pair))
    raise _Failed(
        f"off by {error:.3g} (allowed {atol:g} + {rtol:g}·|expected|): expected "
        f"({_fmt(want[0], digits)}, {_fmt(want[1], digits)}), got ({_fmt(pair[0], digits)}, "
        f"{_fmt(pair[1], digits)})",
        error,
    )


def _pair(returned: Any) -> list[np.ndarray]:
    if isinstance(returned, np.ndarray) and returned.shape == (2, 2):
        return [_point(returned[0], "a point"), _point(returned[1], "a point")]
    if not isinstance(returned, (tuple, list)) or len(returned) != 2:
        raise _Failed(f"expected None or a pair (q0, q1) of points, got {_kind_of(returned)}: "
                      f"{_fmt(returned)}")
    return [_point(q, "each end as an array of shape (2,)") for q in returned]


#: The most vertices a polygon answer may have. Clipping any of the assignment's polygons (at most
#: eight vertices) gives at most 12 in every correct implementation of the corpus; a longer answer
#: is refused by its length alone, before any geometry, so no answer can make the comparison slow
#: or large (the exact comparison of 100 vertices takes well under a second, whatever they are).
MAX_POLYGON_VERTICES = 100


def _vertices(value: Any, what: str) -> np.ndarray:
    _present(value, what)
    if isinstance(value, (list, tuple)) and len(value) == 0:
        return np.zeros((0, 2))
    count = len(value) if isinstance(value, (list, tuple)) else (
        value.shape[0] if isinstance(value, np.ndarray) and value.ndim >= 1 else None)
    if count is not None and count > MAX_POLYGON_VERTICES:
        raise _Failed(f"expected {what}, got {count} vertices: more than the "
                      f"{MAX_POLYGON_VERTICES} a clipped polygon of these inputs can have")
    array = _numbers(value, what)
    if array.size == 0:
        return np.zeros((0, 2))
    if array.ndim != 2 or array.shape[1] != 2:
        raise _Failed(f"expected {what}, got shape {array.shape}")
    _finite(array)
    return array


def _signed_area(vertices: np.ndarray) -> float:
    if len(vertices) < 3:
        return 0.0
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _perimeter(vertices: np.ndarray) -> float:
    if len(vertices) < 2:
        return 0.0
    return float(np.sqrt(((np.roll(vertices, -1, axis=0) - vertices) ** 2).sum(axis=1)).sum())


#: Slabs handled at once by :func:`_difference_area` (bounds its scratch memory).
_SLAB_CHUNK = 2048


def _difference_area(want: np.ndarray, got: np.ndarray) -> float:
    """The area over which the two outlines' winding numbers differ, each unit of difference
    counted once: ``∫ |w_want(p) - w_got(p)| dp``, computed exactly from the geometry.

    The plane is cut into vertical slabs at every vertex and at every crossing of two edges (of
    either outline, with each other or with themselves). Inside a slab no edges cross, so they
    are ordered from bottom to top, the winding difference is constant between neighbours, and
    each gap is a trapezoid whose area is its width times its height at the slab's middle.
    Repeated vertices, zero-area bridges and the start vertex change nothing.
    """
    starts, ends, weights = [], [], []
    for vertices, weight in ((want, 1.0), (got, -1.0)):
        if len(vertices) >= 2:
            starts.append(vertices)
            ends.append(np.roll(vertices, -1, axis=0))
            weights.append(np.full(len(vertices), weight))
    if not starts:
        return 0.0
    a, b, w = np.vstack(starts), np.vstack(ends), np.concatenate(weights)
    dx = b[:, 0] - a[:, 0]
    keep = dx != 0.0   # vertical edges bound no slab
    if not np.any(keep):
        return 0.0
    a, b, w, dx = a[keep], b[keep], w[keep], dx[keep]
    rightward = dx > 0
    left = np.where(rightward[:, None], a, b)
    right = np.where(rightward[:, None], b, a)
    # An edge adds its outline's weight, with its direction's sign, to every point above it.
    step = w * np.where(rightward, 1.0, -1.0)
    slope = (right[:, 1] - left[:, 1]) / (right[:, 0] - left[:, 0])
    # Every proper crossing of two edges: p + t r meets q + u s with 0 < t, u < 1.
    r = right - left
    cross = r[:, None, 0] * r[None, :, 1] - r[:, None, 1] * r[None, :, 0]
    qp = left[None, :, :] - left[:, None, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qp[..., 0] * r[None, :, 1] - qp[..., 1] * r[None, :, 0]) / cross
        u = (qp[..., 0] * r[:, None, 1] - qp[..., 1] * r[:, None, 0]) / cross
    hit = (cross != 0) & (t > 0) & (t < 1) & (u > 0) & (u < 1)
    crossings = (left[:, None, 0] + t * r[:, None, 0])[hit]
    xs = np.unique(np.concatenate([left[:, 0], right[:, 0], crossings]))
    if len(xs) < 2:
        return 0.0
    total = 0.0
    for first in range(0, len(xs) - 1, _SLAB_CHUNK):
        low, high = xs[first:first + _SLAB_CHUNK], xs[first + 1:first + _SLAB_CHUNK + 1]
        low = low[:len(high)]
        middle = 0.5 * (low + high)
        spans = (left[None, :, 0] <= low[:, None]) & (right[None, :, 0] >= high[:, None])
        height = np.where(spans, left[None, :, 1] + (middle[:, None] - left[None, :, 0])
                          * slope[None, :], np.inf)
        order = np.argsort(height, axis=1, kind="stable")
        height = np.take_along_axis(height, order, axis=1)
        level = np.cumsum(np.take_along_axis(np.where(spans, step[None, :], 0.0), order,
                                             axis=1), axis=1)
        with np.errstate(invalid="ignore"):
            gap = height[:, 1:] - height[:, :-1]
        inside = np.isfinite(gap)
        area = np.where(inside, np.abs(level[:, :-1]) * np.where(inside, gap, 0.0), 0.0)
        total += float((area.sum(axis=1) * (high - low)).sum())
    return total


def _window_of(options: dict) -> np.ndarray | None:
    window = options.get("window")
    if window is None:
        return None
    box = np.asarray(window, dtype=float).reshape(-1)
    return box if box.shape == (4,) and np.all(np.isfinite(box)) else None


def _outside_window(got: np.ndarray, box: np.ndarray, slack: float) -> int | None:
    """The first vertex of ``got`` farther than ``slack`` outside the window, if any."""
    if len(got) == 0:
        return None
    outside = ((got[:, 0] < box[0] - slack) | (got[:, 0] > box[2] + slack)
               | (got[:, 1] < box[1] - slack) | (got[:, 1] > box[3] + slack))
    return int(np.argmax(outside)) if np.any(outside) else None


def _polygon_region(expected, returned, *, validity: bool = True, **options) -> Verdict:
    """clip_polygon's answer as an oriented region: the same winding number everywhere.

    Any start vertex, repeated consecutive vertices and zero-area bridges leave the winding
    number unchanged; the wrong orientation negates it. Every vertex must lie in the clipping
    window (option ``window``, checked when ``validity``), and the two regions are compared
    exactly (:func:`_difference_area`), with a tolerance set by the expected polygon and the
    window only: nothing the answer holds can widen it.
    """
    want = _vertices(expected, "a list of (x, y) vertices")
    got = _vertices(returned, "a list of (x, y) vertices, or [] when nothing is inside")
    atol, rtol = _tolerance(options)
    box = _window_of(options)
    known = [want, np.zeros((1, 2))] + ([box.reshape(2, 2)] if box is not None else [])
    scale = float(np.abs(np.vstack(known)).max()) or 1.0
    position_tol = atol + rtol * scale
    if validity and box is not None:
        index = _outside_window(got, box, position_tol)
        if index is not None:
            raise _Failed(
                f"vertex {index} {_fmt(got[index])} lies outside the window "
                f"{_fmt(box)}: a clipped polygon stays inside it",
                float(max(box[0] - got[index, 0], got[index, 0] - box[2],
                          box[1] - got[index, 1], got[index, 1] - box[3])))
    frame = _perimeter(np.array([[box[0], box[1]], [box[2], box[1]], [box[2], box[3]],
                                 [box[0], box[3]]])) if box is not None else 0.0
    area_tol = 2.0 * position_tol * max(_perimeter(want), frame, scale)
    want_area, got_area = _signed_area(want), _signed_area(got)
    # The regions differ at least by their areas' difference: the exact comparison runs only
    # when that does not already settle it (a wrong answer's area rarely matches).
    if abs(got_area - want_area) > area_tol:
        difference = abs(got_area - want_area)
    else:
        difference = _difference_area(want, got)
        if difference <= area_tol:
            return Verdict(True, "", difference)
    if abs(want_area) <= area_tol and _difference_area(np.zeros((0, 2)), want) <= area_tol:
        raise _Failed(
            f"expected [] (nothing is inside), got {len(got)} vertices enclosing area "
            f"{_difference_area(np.zeros((0, 2)), got):.6g}", difference)
    if len(got) == 0:
        raise _Failed(f"returned [], but part of the polygon is inside (area {abs(want_area):.6g})",
                      abs(want_area))
    if abs(got_area + want_area) <= area_tol and _difference_area(want[::-1], got) <= area_tol:
        turn = "counter-clockwise" if want_area > 0 else "clockwise"
        raise _Failed(
            f"the right region, but it runs the other way round: the input is {turn}, and the "
            f"clipped polygon must keep its orientation",
            difference,
        )
    raise _Failed(
        f"a different region: expected signed area {want_area:.6g}, got {got_area:.6g}; the "
        f"regions differ over {'at least ' if difference == abs(got_area - want_area) else ''}"
        f"{difference:.3g} square units; expected {_fmt(want)}, "
        f"got {_fmt(got)}",
        difference,
    )


# --------------------------------------------------------------------------- short answers
# A concept question's answer is typed by hand, so the natural variants are read ("b", "B: c0 &
# c1 != 0", "X and Z", "2"); an answer that cannot be read says so and names the form it takes,
# never the accepted answer.

_CHOICE = re.compile(r"^\s*\(?\s*([A-Za-z])\s*\)?\s*(?:[:.)\-]|$)")
_AXIS_WORDS = re.compile(r"\band\b|[,;/&+]|\s+", re.IGNORECASE)


def _unreadable(what: str, returned: Any) -> _Failed:
    return _Failed(f"could not read the answer as {what}: got {_kind_of(returned)} "
                   f"{_fmt(returned)}")


def _choice(expected, returned, **options) -> Verdict:
    """One letter of a multiple choice: ``"B"``, ``"b"``, ``" (B) "`` or ``"B: c0 & c1 != 0"``."""
    match = _CHOICE.match(returned) if isinstance(returned, str) else None
    if match is None:
        raise _unreadable("one letter", returned)
    letter = match.group(1).upper()
    if letter != str(expected).upper():
        raise _Failed(f"expected {str(expected).upper()}, got {letter}")
    return Verdict(True, "", None)


def _axis_names(value: Any) -> frozenset | None:
    if isinstance(value, str):
        names = [part for part in _AXIS_WORDS.split(value.lower()) if part]
        if len(names) == 1 and len(names[0]) > 1:   # "xz"
            names = list(names[0])
    elif isinstance(value, (set, frozenset, list, tuple)):
        if not all(isinstance(item, str) for item in value):
            return None
        names = [item.strip().lower() for item in value]
    else:
        return None
    if not names or any(name not in ("x", "y", "z") for name in names):
        return None
    return frozenset(names)


def _axes(expected, returned, **options) -> Verdict:
    """A set of axis names, order and case ignored: ``{"x", "z"}``, ``"X and Z"``, ``"xz"``."""
    got = _axis_names(returned)
    if got is None:
        raise _unreadable("axis names (x, y, z)", returned)
    want = frozenset(str(name).lower() for name in expected)
    if got != want:
        raise _Failed(f"expected the axes {sorted(want)}, got {sorted(got)}")
    return Verdict(True, "", None)


def _number(expected, returned, **options) -> Verdict:
    """A real number; a string that reads as one (``"2"``, ``" 0.5 "``) counts too."""
    if isinstance(returned, str):
        try:
            returned = float(returned.strip())
        except ValueError:
            raise _unreadable("a number", returned) from None
    if isinstance(returned, (bool, np.bool_)) or not (
            _is_real(returned) or (isinstance(returned, np.ndarray) and returned.shape == ()
                                   and returned.dtype.kind in "iuf")):
        raise _unreadable("a number", returned)
    return _scalar(expected, float(returned), **options)


# --------------------------------------------------------------------------- the table


def _guarded(check: Callable[..., Verdict]) -> Callable[..., Verdict]:
    def run(expected, returned, **options) -> Verdict:
        try:
            return check(expected, returned, **options)
        except _Failed as failed:
            return failed.verdict
        except Exception as exc:  # a value no layer foresaw: a failed verdict, never a crash
            return Verdict(False, f"could not be compared ({type(exc).__name__}): "
                                  f"got {_kind_of(returned)}", None)

    run.__name__ = check.__name__.lstrip("_")
    run.__doc__ = check.__doc__
    return run


#: comparison kind -> ``check(expected, returned, **options) -> Verdict``
COMPARISONS: dict[str, Callable[..., Verdict]] = {
    name: _guarded(check)
    for name, check in {
        "array": _array,
        "scalar": _scalar,
        "int": _int,
        "bool": _bool,
        "raises": _raises,
        "quaternion": _quaternion,
        "quaternion_signed": _quaternion_signed,
        "quaternion_path": _quaternion_path,
        "rotation_matrix": _rotation_matrix,
        "shortest_arc": _shortest_arc,
        "euler": _euler,
        "axis_angle": _axis_angle,
        "segment_or_none": _segment_or_none,
        "polygon_region": _polygon_region,
        "choice": _choice,
        "axes": _axes,
        "number": _number,
    }.items()
}


def compare(kind: str, expected: Any, returned: Any, **options) -> Verdict:
    """Judge ``returned`` against ``expected`` with the comparison ``kind``.

    Parameters
    ----------
    kind : str
        A key of :data:`COMPARISONS`.
    expected : Any
        The reference's answer (for ``"raises"``, the exception's name).
    returned : Any
        The submission's decoded answer; a :class:`Raised` when the call raised.
    **options
        ``atol`` and ``rtol`` (absolute and relative tolerance); ``order`` for ``"euler"``;
        ``touch`` for ``"segment_or_none"``; ``axis_atol`` for ``"axis_angle"``; ``u`` and ``v``
        (the two directions) for ``"shortest_arc"``.

    Returns
    -------
    Verdict
        Never raises; an unknown kind or an unreadable value gives a failed verdict.
    """
    check = COMPARISONS.get(kind)
    if check is None:
        return Verdict(False, f"unknown comparison {kind!r}", None)
    return check(expected, returned, **options)


def _non_finite(value: Any) -> bool | None:
    """True if value holds NaN/inf, False if all finite numbers, None if not numeric."""
    try:
        array = np.asarray(value)
        if array.dtype.kind == "c":
            return bool(not np.all(np.isfinite(array)))
        array = array.astype(float)
    except (TypeError, ValueError, OverflowError):
        if isinstance(value, (tuple, list)):
            parts = [_non_finite(part) for part in value]
            if any(part is None for part in parts):
                return None
            return any(parts)
        return None
    return bool(not np.all(np.isfinite(array)))


def same(kind: str, model: Any, returned: Any, **options) -> bool:
    """Whether two answers agree under ``kind``'s notion of equal, validity checks aside.

    Used by the diagnosis to ask "is this the answer the misconception gives?": ranges and unit
    length are not checked (the misconception may break them), NaN agrees with NaN, and an
    exception agrees with the same exception.
    """
    if isinstance(model, Raised) or isinstance(returned, Raised):
        return (isinstance(model, Raised) and isinstance(returned, Raised)
                and model.name == returned.name)
    if model is None or returned is None:
        return model is None and returned is None
    if kind in ("int", "bool"):
        return compare(kind, model, returned).ok
    model_nan, returned_nan = _non_finite(model), _non_finite(returned)
    if model_nan or returned_nan:
        if not (model_nan and returned_nan):
            return False
        try:
            return np.shape(np.asarray(model)) == np.shape(np.asarray(returned))
        except (TypeError, ValueError, OverflowError):
            return False
    if kind in ("euler", "axis_angle", "polygon_region"):
        return compare(kind, model, returned, validity=False, **options).ok
    if kind == "shortest_arc":
        return compare("quaternion", model, returned, **options).ok
    return compare(kind, model, returned, **options).ok
