"""What a drag does, without any widget: the arcball's orientation and the orbiting camera.

The widgets in :mod:`autograder.student.widgets` and their replays both run these state machines,
so a drag in the browser and the same drag replayed headless give the same numbers. The student's
own functions do the mathematics; a function that raises or returns something unusable leaves
the state as it was and records the error as a sentence to show.

Conventions: pixels are ``(x, y)`` with x to the right and y downwards from the picture's top-left
corner (the browser's and the contract's ``arcball_point`` convention).
"""

from __future__ import annotations

import math
import traceback
from typing import Callable

import numpy as np


def _function_name(function: Callable) -> str:
    return getattr(function, "__name__", type(function).__name__)


def _describe_error(function: Callable, exc: BaseException) -> str:
    """``"arcball_update raised ValueError: ..."`` plus the line of the student's code."""
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" (line {frames[-1].lineno}: {frames[-1].line})" if frames and frames[-1].line else ""
    return f"{_function_name(function)} raised {type(exc).__name__}: {exc}{where}"


def _numbers(value, shape: tuple, function: Callable) -> np.ndarray:
    """``value`` as a finite float array of ``shape``, or ``ValueError`` saying what it was."""
    name = _function_name(function)
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} returned {type(value).__name__}, not numbers") from None
    if array.shape != shape:
        raise ValueError(f"{name} returned shape {array.shape}, expected {shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} returned {np.array2string(array, precision=4)}, "
                         "which is not finite")
    return array


def _pixel(point) -> tuple[float, float]:
    x, y = point
    return float(x), float(y)


class DragState:
    """Press, move and release, with the state at press kept until the release.

    Subclasses define :meth:`_at_press` (remember the state at mouse-down) and :meth:`_during`
    (the state for a drag from ``start`` to ``current``).

    Attributes
    ----------
    pressed : bool
        Whether a drag is going on.
    start : (float, float) or None
        Where the current (or last) drag began.
    current : (float, float) or None
        The last position seen.
    error : str
        What the student's function last raised or returned wrongly ("" when all went well).

    Parameters
    ----------
    function : callable
        The student's function that a drag calls, named in error messages.
    """

    def __init__(self, function: Callable):
        self.function = function
        self.pressed = False
        self.start = None
        self.current = None
        self.error = ""

    def press(self, point) -> None:
        """Mouse button down at ``point`` (pixels)."""
        self.pressed = True
        self.start = self.current = _pixel(point)
        self._at_press()

    def move(self, point) -> bool:
        """The mouse is at ``point`` while the button is down; returns whether the state changed."""
        if not self.pressed:
            return False
        self.current = _pixel(point)
        return self._update()

    def release(self, point=None) -> bool:
        """Mouse button up (at ``point``, or where it was last); returns whether it moved."""
        if not self.pressed:
            return False
        changed = self.move(point) if point is not None else False
        self.pressed = False
        return changed

    def _update(self) -> bool:
        try:
            self._during(self.start, self.current)
        except Exception as exc:  # the student's code: show what went wrong, keep going
            self.error = (str(exc) if isinstance(exc, _Unusable)
                          else _describe_error(self.function, exc))
            return False
        self.error = ""
        return True

    def _at_press(self) -> None:
        raise NotImplementedError

    def _during(self, start, current) -> None:
        raise NotImplementedError


class _Unusable(ValueError):
    """A student's function returned something the picture cannot use."""


class ArcballState(DragState):
    """The arcball: the orientation follows ``arcball_update`` while dragging.

    Parameters
    ----------
    arcball_update : callable
        ``arcball_update(q_down, start, current, width, height) -> (4,)`` (the student's).
    width, height : int
        The picture's size in pixels; the ball's radius is ``min(width, height) / 2``.
    orientation : (4,) array_like
        The starting orientation ``[x, y, z, w]``.

    Attributes
    ----------
    orientation : numpy.ndarray, shape (4,)
        As the student's function returned it (not normalised: a bug should show).
    q_down : numpy.ndarray, shape (4,)
        The orientation when the button went down.
    """

    def __init__(self, arcball_update: Callable, width: int, height: int,
                 orientation=(0.0, 0.0, 0.0, 1.0)):
        super().__init__(arcball_update)
        self.arcball_update = arcball_update
        self.width, self.height = int(width), int(height)
        self.orientation = np.asarray(orientation, dtype=float).copy()
        self.q_down = self.orientation.copy()

    def _at_press(self) -> None:
        self.q_down = self.orientation.copy()

    def _during(self, start, current) -> None:
        q = self.arcball_update(self.q_down.copy(), start, current, self.width, self.height)
        try:
            self.orientation = _numbers(q, (4,), self.arcball_update)
        except ValueError as exc:
            raise _Unusable(str(exc)) from None

    def describe(self) -> str:
        """The state as a line of text: ``q = [x, y, z, w]``."""
        return "q = [" + ", ".join(f"{v:.6f}" for v in self.orientation) + "]"


def matrix_of(quat_to_matrix: Callable, q) -> np.ndarray:
    """``quat_to_matrix(q)`` checked to be a finite (3, 3) array (``ValueError`` saying why not)."""
    try:
        value = quat_to_matrix(np.asarray(q, dtype=float).copy())
    except Exception as exc:  # the student's code
        raise ValueError(_describe_error(quat_to_matrix, exc)) from None
    return _numbers(value, (3, 3), quat_to_matrix)


class OrbitState(DragState):
    """The orbiting camera: a drag turns the eye about the target through ``orbit_eye``.

    A drag from ``start`` to ``current`` asks for ``yaw = (current_x - start_x) * k`` and
    ``pitch = (current_y - start_y) * k`` with ``k = radians_per_pixel``, applied to the eye at
    mouse-down: ``eye = orbit_eye(eye_down, target, yaw, pitch, up)``. The signs make the camera
    follow the mouse: a drag to the right swings the eye to its right round the target (so the
    model turns to the left), and a drag up raises the eye (so the model's top tilts into view).

    Parameters
    ----------
    orbit_eye : callable
        ``orbit_eye(eye, target, yaw, pitch, up) -> (3,)`` (the student's).
    eye, target, up : (3,) array_like
    width, height : int
        The picture's size in pixels.
    radians_per_pixel : float, optional
        Defaults to ``pi / min(width, height)``: a drag across the shorter side is a half turn.
    """

    def __init__(self, orbit_eye: Callable, eye, target, up, width: int, height: int,
                 radians_per_pixel: float | None = None):
        super().__init__(orbit_eye)
        self.orbit_eye = orbit_eye
        self.eye = np.asarray(eye, dtype=float).copy()
        self.target = np.asarray(target, dtype=float).copy()
        self.up = np.asarray(up, dtype=float).copy()
        self.width, self.height = int(width), int(height)
        self.radians_per_pixel = (math.pi / min(self.width, self.height)
                                  if radians_per_pixel is None else float(radians_per_pixel))
        self.eye_down = self.eye.copy()

    def drag_angles(self, start, current) -> tuple[float, float]:
        """``(yaw, pitch)`` in radians for a drag from ``start`` to ``current`` (pixels)."""
        (x0, y0), (x1, y1) = _pixel(start), _pixel(current)
        return (x1 - x0) * self.radians_per_pixel, (y1 - y0) * self.radians_per_pixel

    def _at_press(self) -> None:
        self.eye_down = self.eye.copy()

    def _during(self, start, current) -> None:
        yaw, pitch = self.drag_angles(start, current)
        eye = self.orbit_eye(self.eye_down.copy(), self.target.copy(), yaw, pitch, self.up.copy())
        try:
            self.eye = _numbers(eye, (3,), self.orbit_eye)
        except ValueError as exc:
            raise _Unusable(str(exc)) from None

    def describe(self) -> str:
        """The state as a line of text: ``eye = [x, y, z]``."""
        return "eye = [" + ", ".join(f"{v:.6f}" for v in self.eye) + "]"


def view_of(look_at: Callable, eye, target, up) -> np.ndarray:
    """``look_at(eye, target, up)`` checked to be a finite (4, 4) array."""
    try:
        value = look_at(np.asarray(eye, dtype=float).copy(), np.asarray(target, dtype=float).copy(),
                        np.asarray(up, dtype=float).copy())
    except Exception as exc:  # the student's code
        raise ValueError(_describe_error(look_at, exc)) from None
    return _numbers(value, (4, 4), look_at)


def drag_path(drag, steps: int) -> list[tuple[float, float]]:
    """The pixel positions of one recorded drag, with ``steps`` positions per segment.

    Parameters
    ----------
    drag : sequence of (x, y)
        At least two points: where the button went down, any waypoints, where it came up.
    steps : int
        Positions per segment between consecutive points (the last one is the point itself).

    Returns
    -------
    list of (float, float)
        The press point first, then every position the mouse passes.
    """
    points = [_pixel(p) for p in drag]
    if len(points) < 2:
        raise ValueError("a drag needs at least two points: where it starts and where it ends")
    path = [points[0]]
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        path += [(x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps)
                 for k in range(1, steps + 1)]
    return path
