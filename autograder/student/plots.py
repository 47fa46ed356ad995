"""The comparison picture of one function's cases: what was expected against what came back.

One figure per graded function, drawn from the plain records of :mod:`autograder.student.report`. The
failed cases come first (with one passed case for context where there is room), each in its own
panel titled with the case's label; the expected value is drawn in blue with solid lines, the
returned one in orange with dashed lines, and the inputs in grey dotted lines. Cases that expect a
``ValueError`` are listed as text, not drawn.

A submission can return anything (``None``, a string, the wrong shape, NaN, a number too large to
draw), so every value is decoded defensively and every panel draws what it can and writes the rest
into its axes: a picture never fails because the answer was wrong.

Figures are built on :class:`matplotlib.figure.Figure` with the Agg canvas, never through pyplot,
so nothing global is touched and figures can be made in parallel. They are kept small and cheap
(no tick labels, fixed layout, one legend) because the class grader draws one per function for
every submission. Three-dimensional scenes are drawn as a fixed orthographic projection on flat
axes, which is several times faster than ``mplot3d`` and looks the same from one fixed view.

This module ships to students: it imports only NumPy, matplotlib and :mod:`autograder.student.report`.

Example
-------
>>> from autograder.student.plots import save_figures
>>> paths = save_figures(result, "feedback/")        # doctest: +SKIP
>>> paths["clip_line"]                              # doctest: +SKIP
PosixPath('feedback/clipping-clip_line.png')
"""

from __future__ import annotations

import io
import os
import re
import textwrap
import threading
from math import cos, radians, sin
from pathlib import Path
from typing import Any, Callable

import numpy as np
from matplotlib import rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Polygon, Rectangle

from .report import AssignmentResult, CaseResult, FunctionResult

__all__ = ["PICTURES", "draw", "figure_for", "pictured", "png_bytes", "save_figures"]

EXPECTED = {"color": "#1f6fb4", "linestyle": "-", "linewidth": 2.2}
RETURNED = {"color": "#e8711a", "linestyle": "--", "linewidth": 1.6}
INPUT = {"color": "#8c8c8c", "linestyle": ":", "linewidth": 1.2}
FAINT = {"color": "#d9d9d9", "linestyle": "-", "linewidth": 0.7}

#: At most this many panels per figure, so that a figure stays small and fast.
MAX_PANELS = 3
PANEL_WIDTH_IN = 2.2
FIGURE_HEIGHT_IN = 2.6
#: 110 dpi: panels of about 240 pixels with labels of about 11, legible beside the drawing.
DPI = 110

#: Returned coordinates farther than this many scene sizes from the scene are drawn clipped.
_FAR = 3.0
_FONT = 7.0


# --------------------------------------------------------------------------------------------
# Decoding values that may be anything
# --------------------------------------------------------------------------------------------


class _Undrawable(Exception):
    """A value that cannot be drawn; the message says why, in a few words."""


def _describe(value: Any) -> str:
    """A few words about a value that is not what a picture needs."""
    if value is None:
        return "None"
    if isinstance(value, (str, bytes)):
        text = value if isinstance(value, str) else value.decode("utf-8", "replace")
        return "a string " + repr(text[:24] + ("…" if len(text) > 24 else ""))
    return f"a {type(value).__name__}"


def _array(value: Any, shape: tuple[int, ...] | None = None, name: str = "value") -> np.ndarray:
    """``value`` as a float array of ``shape``, with NaN where it was not finite.

    ``shape`` may use ``-1`` for "any length". Raises :class:`_Undrawable` with a short reason.
    """
    if value is None or isinstance(value, (str, bytes, dict)):
        raise _Undrawable(f"{name} is {_describe(value)}")
    try:
        raw = np.asarray(value)
        if raw.dtype.kind == "c":
            raise _Undrawable(f"{name} is complex")
        array = raw.astype(float)
    except _Undrawable:
        raise
    except Exception:
        raise _Undrawable(f"{name} is not numbers ({_describe(value)})") from None
    if shape is not None:
        fits = array.ndim == len(shape) and all(
            want in (-1, got) for want, got in zip(shape, array.shape)
        )
        if not fits:
            wanted = "(" + ", ".join("k" if s == -1 else str(s) for s in shape) + ")"
            raise _Undrawable(f"{name} has shape {array.shape}, not {wanted}")
    array = array.copy()
    array[~np.isfinite(array)] = np.nan
    return array


def _scalar(value: Any, name: str = "value") -> float:
    if isinstance(value, (bool, np.bool_)):
        return float(value)
    return float(_array(value, (), name))


def _has_nan(array: np.ndarray) -> bool:
    return bool(np.isnan(array).any())


def _rotation_matrix(representation: str, value: Any, order: Any = "xyz") -> np.ndarray:
    """The 3×3 matrix that an answer in ``representation`` stands for (SciPy's ``Rotation``).

    ``"quaternion"``: a scalar-last quaternion, scaled by ``|q|²`` when q is not unit, on purpose:
    a quaternion that is not normalised then draws as a triad of the wrong length instead of being
    silently corrected. ``"euler"``: extrinsic angles about the world axes ``order``.
    ``"axis_angle"``: a pair ``(axis, angle)``.
    """
    from scipy.spatial.transform import Rotation

    if representation == "quaternion":
        q = _array(value, (4,), "value")
        norm2 = float(q @ q)
        if not np.isfinite(norm2) or norm2 < 1e-24:
            raise _Undrawable("value is a zero quaternion" if np.isfinite(norm2)
                              else "value has NaN")
        return Rotation.from_quat(q).as_matrix() * norm2
    if representation == "euler":
        angles = _array(value, (3,), "value")
        if not isinstance(order, str) or sorted(order) != ["x", "y", "z"]:
            raise _Undrawable(f"order {order!r} is not an axis order")
        if _has_nan(angles):
            raise _Undrawable("value has NaN")
        return Rotation.from_euler(order, angles).as_matrix()
    if representation == "axis_angle":
        if not isinstance(value, (tuple, list)) or len(value) != 2:
            raise _Undrawable(f"value is {_describe(value)}, not a pair (axis, angle)")
        axis, angle = _array(value[0], (3,), "axis"), _scalar(value[1], "angle")
        if _has_nan(axis) or not np.isfinite(angle):
            raise _Undrawable("value has NaN")
        return Rotation.from_rotvec(_unit(axis) * angle).as_matrix()
    raise _Undrawable(f"no rotation is drawn for {_describe(representation)}")


def _turn_axis(matrix: np.ndarray) -> np.ndarray | None:
    """The axis a rotation matrix turns about (``None`` for no turn or no rotation)."""
    from scipy.spatial.transform import Rotation

    if _has_nan(matrix) or np.abs(matrix.T @ matrix - np.eye(3)).max() > 1e-6:
        return None
    vector = Rotation.from_matrix(matrix).as_rotvec()
    return None if np.linalg.norm(vector) < 1e-9 else _unit(vector)


def _unit(vector: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(vector)
    if not np.isfinite(norm) or norm < 1e-12:
        raise _Undrawable("a zero vector")
    return vector / norm


# --------------------------------------------------------------------------------------------
# Drawing primitives
# --------------------------------------------------------------------------------------------


def _view_basis(azimuth_deg: float = 35.0, elevation_deg: float = 22.0) -> np.ndarray:
    """Rows: the screen's right and up directions in world coordinates (y up in the world)."""
    az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
    toward_viewer = np.array([np.sin(az) * np.cos(el), np.sin(el), np.cos(az) * np.cos(el)])
    right = np.cross([0.0, 1.0, 0.0], toward_viewer)
    right /= np.linalg.norm(right)
    up = np.cross(toward_viewer, right)
    return np.array([right, up])


_VIEW = _view_basis()
_CIRCLE = np.linspace(0.0, 2.0 * np.pi, 61)


def _project(points: np.ndarray) -> np.ndarray:
    """(..., 3) world points to (..., 2) screen points of the fixed view."""
    return points @ _VIEW.T


def _line(ax, xs, ys, marker: str | None = None, **props) -> None:
    """A Line2D added directly: ``Axes.plot`` parses its arguments at a cost paid per call."""
    if marker is not None:
        props.setdefault("linestyle", "none")
        props["marker"] = marker
    ax.add_artist(Line2D(np.atleast_1d(xs), np.atleast_1d(ys), **props))


def _note(ax, lines: list[str], color: str = "#444444", top: bool = False) -> None:
    """Write short lines into the axes, wrapped to the panel's width."""
    wrapped = []
    for line in lines:
        wrapped.extend(textwrap.wrap(line, 40) or [""])
    if not wrapped:
        return
    y, va = (0.98, "top") if top else (0.02, "bottom")
    ax.text(0.02, y, "\n".join(wrapped[:8]), transform=ax.transAxes, fontsize=_FONT - 0.5,
            color=color, va=va, ha="left", zorder=10)


def _arrow(ax, start, end, style: dict, head: float = 0.07) -> None:
    """A shaft in the given style and a filled head ``head`` panel-widths long.

    Drawn as a line and a triangle in data coordinates (the panels have equal aspect), which is
    several times cheaper to render than an annotation arrow.
    """
    start, end = np.asarray(start, float), np.asarray(end, float)
    span = abs(np.subtract(*ax.get_xlim()))
    direction = end - start
    length = float(np.hypot(*direction))
    if not np.isfinite(length):
        return
    size = min(head * span, 0.6 * length)
    _line(ax, [start[0], end[0]], [start[1], end[1]], color=style["color"],
            linestyle=style["linestyle"], linewidth=style["linewidth"], zorder=4,
            solid_capstyle="butt", dash_capstyle="butt")
    if length < 1e-12 or size <= 0:
        return
    along = direction / length
    across = np.array([-along[1], along[0]])
    base = end - size * along
    ax.add_artist(Polygon(np.array([end, base + 0.4 * size * across,
                                    base - 0.4 * size * across]),
                          facecolor=style["color"], zorder=4, linewidth=0))


def _clip_to(points: np.ndarray, low: np.ndarray, high: np.ndarray) -> tuple[np.ndarray, bool]:
    """Clamp points into a box far around the scene; say whether any had to move."""
    clamped = np.clip(points, low, high)
    moved = bool(np.any(np.abs(clamped - points) > 0, where=~np.isnan(points)))
    return clamped, moved


def _scene_3d(ax, radius: float = 1.0, sphere: bool = True) -> None:
    """Faint world axes (labelled) and the silhouette of a sphere of ``radius``."""
    for k in range(3):
        tip = np.zeros(3)
        tip[k] = 1.25 * radius
        x, y = _project(np.array([-tip, tip])).T
        _line(ax, x, y, **FAINT, zorder=0)
    if sphere:
        _line(ax, radius * np.cos(_CIRCLE), radius * np.sin(_CIRCLE), **FAINT, zorder=0)
    lim = 1.45 * radius
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)


def _vector_3d(ax, vector: np.ndarray, style: dict, label: str | None = None,
               origin: np.ndarray | None = None, limit: float = 1.4) -> bool:
    """An arrow from ``origin`` along ``vector`` in the fixed view; False if it had to be cut."""
    origin = np.zeros(3) if origin is None else origin
    if _has_nan(vector):
        return True
    length = float(np.linalg.norm(vector))
    shown = vector if length <= limit else vector * (limit / length)
    start, end = _project(np.array([origin, origin + shown]))
    _arrow(ax, start, end, style)
    if label:
        ax.text(*(end + 0.06 * (end - start)), label, fontsize=_FONT, color=style["color"],
                ha="center", va="center")
    return length <= limit


def _triad(ax, matrix: np.ndarray, style: dict, labels=("x", "y", "z"),
           beside: np.ndarray | None = None) -> list[str]:
    """The columns of ``matrix`` as three labelled arrows; notes on what could not be shown.

    A column that lies on the same column of ``beside`` (the expected triad) is left unlabelled:
    its label would only cover the other one.
    """
    notes = []
    for k in range(3):
        column = matrix[:, k]
        if _has_nan(column):
            notes.append(f"column {k} has NaN")
            continue
        label = labels[k]
        if beside is not None and np.linalg.norm(column - beside[:, k]) < 0.1:
            label = None
        if not _vector_3d(ax, column, style, label):
            notes.append(f"column {k} is longer than shown")
    return notes


def _window_box(window: Any) -> np.ndarray:
    box = _array(window, (4,), "window")
    xmin, ymin, xmax, ymax = box
    if not (xmin < xmax and ymin < ymax):
        raise _Undrawable("the window is empty")
    return box


def _frame_2d(ax, box: np.ndarray, extra: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Limits around the window and the given points; returns the clamp box for far points."""
    xmin, ymin, xmax, ymax = box
    points = [np.array([[xmin, ymin], [xmax, ymax]])]
    points += [p.reshape(-1, 2) for p in extra if p.size]
    stacked = np.vstack(points)
    stacked = stacked[~np.isnan(stacked).any(axis=1)]
    low, high = stacked.min(axis=0), stacked.max(axis=0)
    pad = 0.12 * max(float((high - low).max()), 1e-9)
    ax.set_xlim(low[0] - pad, high[0] + pad)
    ax.set_ylim(low[1] - pad, high[1] + pad)
    ax.add_patch(Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=True,
                           facecolor="#f4f4f4", edgecolor="#333333", linewidth=1.0, zorder=0))
    span = float(max(high[0] - low[0], high[1] - low[1], 1e-9))
    return low - _FAR * span, high + _FAR * span


# --------------------------------------------------------------------------------------------
# One panel per case, by function kind
# --------------------------------------------------------------------------------------------


def _inputs(case: CaseResult) -> dict:
    return case.inputs if isinstance(case.inputs, dict) else {}


def _returned(case: CaseResult, decode: Callable[[Any], Any]) -> tuple[Any, str | None]:
    """Decode the returned value, or say in a few words why there is nothing to draw."""
    if case.status in ("error", "timeout", "crash", "missing") and case.returned is None:
        reason = {"error": "it raised", "timeout": "it timed out", "crash": "it crashed",
                  "missing": "the function is missing"}[case.status]
        return None, f"returned nothing: {reason}"
    try:
        return decode(case.returned), None
    except _Undrawable as problem:
        return None, f"returned {str(problem).removeprefix('value ')}"


def _draw_outcode(ax, case: CaseResult, kind: str) -> list[str]:
    point = _array(_inputs(case).get("point"), (2,), "point")
    box = _window_box(_inputs(case).get("window"))
    clamp_low, clamp_high = _frame_2d(ax, box, [point])
    xmin, ymin, xmax, ymax = box
    x_low, x_high = ax.get_xlim()
    y_low, y_high = ax.get_ylim()
    for x in (xmin, xmax):
        _line(ax, [x, x], [y_low, y_high], **INPUT, zorder=1)
    for y in (ymin, ymax):
        _line(ax, [x_low, x_high], [y, y], **INPUT, zorder=1)

    def region(code: int):
        if code & 12 == 12 or code & 3 == 3:
            return None
        xs = (x_low, xmin) if code & 1 else (xmax, x_high) if code & 2 else (xmin, xmax)
        ys = (y_high, ymax) if code & 8 else (y_low, ymin) if code & 4 else (ymin, ymax)
        return xs, ys

    def decode(value):
        if isinstance(value, (bool, np.bool_)):
            raise _Undrawable(f"a bool {value}")
        number = _scalar(value)
        if not float(number).is_integer() or not 0 <= number <= 15:
            raise _Undrawable(f"{value!r}, not a 4-bit code")
        return int(number)

    expected = decode(case.expected)
    returned, problem = _returned(case, decode)
    notes = [f"expected {expected:04b}"]
    shapes = [(expected, EXPECTED, None)]
    if returned is not None:
        shapes.append((returned, RETURNED, "////"))
        notes.append(f"returned {returned:04b}")
    for code, style, hatch in shapes:
        area = region(code)
        if area is None:
            notes.append(f"{code:04b} has opposite bits set: no region")
            continue
        (x0, x1), (y0, y1) = area
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, facecolor=style["color"],
                               alpha=0.22, hatch=hatch, edgecolor=style["color"],
                               linewidth=0, zorder=1))
    if not _has_nan(point):
        _line(ax, *np.clip(point, clamp_low, clamp_high), "o", color="black", markersize=4,
                zorder=5)
    if problem:
        notes.append(problem)
    return notes


def _segment(value: Any) -> np.ndarray | None:
    """A clip_line answer: ``None`` for nothing visible, else the (2, 2) visible part."""
    if value is None:
        return None
    if isinstance(value, (str, bytes)):
        raise _Undrawable(f"is {_describe(value)}")
    return _array(value, (2, 2), "value")


def _draw_clip_line(ax, case: CaseResult, kind: str) -> list[str]:
    p0 = _array(_inputs(case).get("p0"), (2,), "p0")
    p1 = _array(_inputs(case).get("p1"), (2,), "p1")
    box = _window_box(_inputs(case).get("window"))
    expected = _segment(case.expected)
    returned, problem = _returned(case, _segment)
    shown = [p0, p1] + ([expected] if expected is not None else [])
    low, high = _frame_2d(ax, box, shown)
    notes = []
    if not (_has_nan(p0) or _has_nan(p1)):
        _arrow(ax, p0, p1, INPUT)
        ax.text(*p0, " p0", fontsize=_FONT, color=INPUT["color"], ha="left", va="bottom")
    for segment, style, what in ((expected, EXPECTED, "expected"), (returned, RETURNED, "returned")):
        if segment is None:
            if what == "expected" or problem is None:
                notes.append(f"{what}: nothing visible (None)")
            continue
        if _has_nan(segment):
            notes.append(f"{what} has NaN")
            continue
        segment, moved = _clip_to(segment, low, high)
        if moved:
            notes.append(f"{what} reaches off the chart")
        if np.allclose(segment[0], segment[1]):
            _line(ax, *segment[0], "o", color=style["color"],
                  markersize=6 if what == "expected" else 4,
                    zorder=4)
        else:
            _arrow(ax, segment[0], segment[1], style, head=0.09)
    if problem:
        notes.append(problem)
    return notes


def _polygon(value: Any) -> np.ndarray:
    """A clip_polygon answer as (k, 2) vertices; ``[]`` gives (0, 2)."""
    if isinstance(value, (list, tuple, np.ndarray)) and len(value) == 0:
        return np.zeros((0, 2))
    return _array(value, (-1, 2), "value")


def _draw_polygon(ax, vertices: np.ndarray, style: dict, fill: bool, hatch: str | None,
                  number: int) -> None:
    """Outline (and fill) with an arrow on each edge; the first ``number`` vertices numbered."""
    finite = vertices[~np.isnan(vertices).any(axis=1)]
    if len(finite) == 0:
        return
    closed = np.vstack([finite, finite[:1]])
    if fill and len(finite) >= 3:
        ax.add_artist(Polygon(finite, facecolor=style["color"], alpha=0.2, hatch=hatch,
                              edgecolor=style["color"] if hatch else "none", linewidth=0,
                              zorder=2))
    _line(ax, closed[:, 0], closed[:, 1], **style, zorder=3)
    edges = np.diff(closed, axis=0)
    middles = closed[:-1] + 0.5 * edges
    lengths = np.linalg.norm(edges, axis=1)
    keep = lengths > 1e-12
    if keep.any():
        directions = edges[keep] / lengths[keep, None]
        size = 0.06 * float(np.ptp(closed, axis=0).max() or 1.0)
        ax.quiver(middles[keep, 0], middles[keep, 1], directions[:, 0] * size,
                  directions[:, 1] * size, color=style["color"], angles="xy",
                  scale_units="xy", scale=1, width=0.012, headwidth=4, headlength=4,
                  pivot="middle", zorder=4)
    if number:
        for index, (x, y) in enumerate(finite[:number]):
            # Expected numbers above-left of the vertex, returned ones below-right.
            returned = style is RETURNED
            ax.text(x, y, f" {index} " if returned else f"{index} ", fontsize=_FONT - 0.5,
                    color=style["color"], ha="left" if returned else "right",
                    va="top" if returned else "bottom", zorder=5)


def _draw_clip_polygon(ax, case: CaseResult, kind: str) -> list[str]:
    vertices = _array(_inputs(case).get("vertices"), (-1, 2), "vertices")
    box = _window_box(_inputs(case).get("window"))
    expected = _polygon(case.expected)
    returned, problem = _returned(case, _polygon)
    low, high = _frame_2d(ax, box, [vertices, expected])
    notes = []
    # Vertex order matters only as orientation, which the edge arrows show; number the vertices
    # of a failed case (the first few) and only the start of a passed one.
    number = 1 if case.passed else 8
    _draw_polygon(ax, vertices, INPUT, fill=False, hatch=None, number=0)
    _draw_polygon(ax, expected, EXPECTED, fill=True, hatch=None, number=number)
    if len(expected) == 0:
        notes.append("expected: nothing inside ([])")
    if returned is not None:
        returned, moved = _clip_to(returned, low, high)
        if moved:
            notes.append("returned reaches off the chart")
        if _has_nan(returned):
            notes.append("returned has NaN vertices")
        if len(returned) == 0:
            notes.append("returned: nothing inside ([])")
        _draw_polygon(ax, returned, RETURNED, fill=True, hatch="////", number=number)
    if problem:
        notes.append(problem)
    return notes


#: Functions whose answer is one quaternion (4,), drawn through its matrix.
#: Picture kinds whose answers are quaternions.
_QUATERNION_PICTURES = ("quaternion", "shortest_arc", "drag_quaternion", "drag_update")


def _norm_notes(quats: np.ndarray) -> list[str]:
    """A note when returned quaternions (rows) are not unit, which their picture hides."""
    norms = np.linalg.norm(quats, axis=1)
    off = np.abs(norms - 1.0) > 1e-6
    if not np.any(off, where=np.isfinite(norms)):
        return []
    worst = norms[np.nanargmax(np.where(np.isfinite(norms), np.abs(norms - 1.0), -1.0))]
    return [f"returned |q| = {worst:.4g}, not 1"]


def _matrix_of(kind: str, inputs: dict) -> Callable[[Any], np.ndarray]:
    """How to turn one answer of picture ``kind`` into the 3×3 matrix it stands for."""
    if kind in _QUATERNION_PICTURES:
        return lambda value: _rotation_matrix("quaternion", value)
    if kind == "view_matrix":
        # The rows of the view matrix's 3×3 block are the camera's axes in world coordinates.
        return lambda value: _array(value, (4, 4), "value")[:3, :3].T
    if kind == "euler_angles":
        order = inputs.get("order", "xyz")
        return lambda value: _rotation_matrix("euler", value, order)
    if kind == "axis_angle":
        return lambda value: _rotation_matrix("axis_angle", value)
    return lambda value: _array(value, (3, 3), "value")


def _sign_notes(case: CaseResult) -> list[str]:
    """q and −q draw the same frame; say so when the two answers differ by the sign."""
    try:
        want, got = _array(case.expected, (4,)), _array(case.returned, (4,))
    except _Undrawable:
        return []
    if case.passed or _has_nan(got) or np.abs(got + want).max() > 1e-6:
        return []
    # The frames are identical, so the numbers must carry the difference (k against −k).
    return [f"expected q = {_signed_text(want)}", f"returned −q = {_signed_text(got)}",
            "the same turn, but this answer is signed"]


def _signed_text(q: np.ndarray) -> str:
    """A quaternion with each component's sign written out: ``[+0, +0, −1, +0]``."""
    parts = [("−" if c < 0 else "+") + f"{abs(c):.3g}" for c in q + 0.0]
    return "[" + ", ".join(parts) + "]"


def _draw_triads(ax, case: CaseResult, kind: str) -> list[str]:
    inputs = _inputs(case)
    to_matrix = _matrix_of(kind, inputs)
    labels = ("right", "up", "back") if kind == "view_matrix" else "xyz"
    notes = []
    _scene_3d(ax)
    given = inputs.get("R")
    if kind == "matrix" and np.shape(given) == (3, 3):
        notes += ["input: " + n for n in _triad(ax, _array(given, (3, 3), "R"), INPUT)]
    expected = to_matrix(case.expected)
    axis = _turn_axis(expected) if kind != "view_matrix" else None
    if axis is not None:
        x, y = _project(np.array([-1.3 * axis, 1.3 * axis])).T
        _line(ax, x, y, **INPUT)
    _triad(ax, expected, EXPECTED, labels)
    returned, problem = _returned(case, to_matrix)
    if returned is not None:
        notes += ["returned " + n for n in _triad(ax, returned, RETURNED, labels, expected)]
        if kind in _QUATERNION_PICTURES:
            notes += _norm_notes(np.asarray(case.returned, float).reshape(1, 4))
            notes += _sign_notes(case)
        if kind == "view_matrix":
            shift = _array(case.returned, (4, 4))[:3, 3] - _array(case.expected, (4, 4))[:3, 3]
            if np.any(np.abs(shift) > 1e-6, where=~np.isnan(shift)):
                notes.append(f"translation off by {np.linalg.norm(shift):.3g}")
    if kind == "euler_angles":
        notes += _angle_notes(case)
    if problem:
        notes.append(problem)
    return notes


def _angle_notes(case: CaseResult) -> list[str]:
    lines = []
    for what, value in (("expected", case.expected), ("returned", case.returned)):
        try:
            degrees = np.degrees(_array(value, (3,)))
            lines.append(f"{what} " + ", ".join(f"{d:.1f}°" for d in degrees))
        except _Undrawable:
            pass
    return lines


def _draw_gimbal(ax, case: CaseResult, kind: str) -> list[str]:
    angles = _array(_inputs(case).get("angles"), (3,), "angles")
    _scene_3d(ax)
    _triad(ax, _rotation_matrix("euler", angles, _inputs(case).get("order", "xyz")), INPUT)
    notes = ["angles " + ", ".join(f"{d:.1f}°" for d in np.degrees(angles)),
             f"expected {case.expected!r}"]
    def decode(value: Any) -> bool:
        if not isinstance(value, (bool, np.bool_)):
            raise _Undrawable(f"value is {_describe(value)}, not a bool")
        return bool(value)

    returned, problem = _returned(case, decode)
    notes.append(problem or f"returned {returned!r}")
    return notes


def _draw_vectors(ax, case: CaseResult, kind: str) -> list[str]:
    """Rotated vectors: the input vector, the rotation axis, expected and returned images."""
    inputs = _inputs(case)
    notes = []
    if kind == "shortest_arc":
        u = _unit(_array(inputs.get("u"), (3,), "u"))
        v = _unit(_array(inputs.get("v"), (3,), "v"))
        start, scale = u, 1.0
        _scene_3d(ax)
        _vector_3d(ax, u, INPUT, "u")
        _vector_3d(ax, v, INPUT, "v")
        image = lambda value: _rotation_matrix("quaternion", value) @ u
    else:
        start = _array(inputs.get("v"), (3,), "v")
        scale = max(float(np.linalg.norm(start)), 1e-9)
        if "q" in inputs:
            q = _array(inputs.get("q"), (4,), "q")
            axis = q[:3]
        else:
            axis = _array(inputs.get("axis"), (3,), "axis")
        _scene_3d(ax, radius=scale)
        if np.linalg.norm(axis) > 1e-12:
            tip = 1.3 * scale * _unit(axis)
            x, y = _project(np.array([-tip, tip])).T
            _line(ax, x, y, color=INPUT["color"], linestyle="-.", linewidth=1.0)
        _vector_3d(ax, start, INPUT, "v", limit=1.4 * scale)
        image = lambda value: _array(value, (3,), "value")
    _vector_3d(ax, image(case.expected), EXPECTED, limit=1.4 * scale)
    returned, problem = _returned(case, image)
    if returned is not None:
        if _has_nan(returned):
            notes.append("returned has NaN")
        elif not _vector_3d(ax, returned, RETURNED, limit=1.4 * scale):
            notes.append("returned is longer than shown")
    if problem:
        notes.append(problem)
    return notes


def _draw_orbit(ax, case: CaseResult, kind: str) -> list[str]:
    eye = _array(_inputs(case).get("eye"), (3,), "eye")
    target = _array(_inputs(case).get("target"), (3,), "target")
    up = _unit(_array(_inputs(case).get("up", (0.0, 1.0, 0.0)), (3,), "up"))
    radius = float(np.linalg.norm(eye - target))
    if not radius > 1e-12:
        raise _Undrawable("eye is at the target")
    to_scene = lambda point: (point - target) / radius
    _scene_3d(ax)
    old = to_scene(eye)
    height = float(old @ up)
    level = old - height * up
    if np.linalg.norm(level) > 1e-9:
        a = _unit(level)
        b = np.cross(up, a)
        ring = height * up + np.sqrt(max(1 - height**2, 0.0)) * (
            np.outer(np.cos(_CIRCLE), a) + np.outer(np.sin(_CIRCLE), b))
        _line(ax, *_project(ring).T, **INPUT)
    _vector_3d(ax, 0.6 * up, INPUT, "up")
    _line(ax, 0, 0, "x", color="black", markersize=5)
    _line(ax, *_project(old), "o", color=INPUT["color"], markersize=4)
    ax.text(*_project(old), " eye", fontsize=_FONT, color=INPUT["color"])
    notes = []
    decode = lambda value: to_scene(_array(value, (3,), "value"))
    expected = decode(case.expected)
    returned, problem = _returned(case, decode)
    for point, style, marker in ((expected, EXPECTED, "o"), (returned, RETURNED, "X")):
        if point is None or _has_nan(point):
            continue
        length = float(np.linalg.norm(point))
        if length > 1.4:
            notes.append(f"returned is {length:.3g}× the distance: drawn at the edge")
            point = point * (1.4 / length)
        elif style is RETURNED and abs(length - 1) > 1e-3:
            notes.append(f"returned is {length:.3g}× the distance from target")
        x, y = _project(np.array([np.zeros(3), point])).T
        _line(ax, x, y, color=style["color"], linestyle=style["linestyle"], linewidth=1.0)
        _line(ax, x[1], y[1], marker, color=style["color"], markersize=6, zorder=5)
    if returned is not None and _has_nan(returned):
        notes.append("returned has NaN")
    if problem:
        notes.append(problem)
    return notes


def _viewport(ax, width: float, height: float) -> tuple[np.ndarray, float]:
    """The viewport in pixels (y down) and its arcball circle; returns centre and radius."""
    if not (width > 0 and height > 0):
        raise _Undrawable("the viewport is empty")
    pad = 0.06 * max(width, height)
    ax.set_xlim(-pad, width + pad)
    ax.set_ylim(height + pad, -pad)
    ax.add_patch(Rectangle((0, 0), width, height, facecolor="#f4f4f4", edgecolor="#333333",
                           linewidth=1.0, zorder=0))
    centre, radius = np.array([width / 2.0, height / 2.0]), min(width, height) / 2.0
    ax.add_patch(Circle(tuple(centre), radius, fill=False, **FAINT, zorder=1))
    return centre, radius


def _to_pixels(point: np.ndarray, centre: np.ndarray, radius: float) -> np.ndarray:
    """Ball coordinates (x right, y up) to pixels (x right, y down)."""
    return centre + radius * np.array([point[0], -point[1]])


def _pixel_size(inputs: dict) -> tuple[float, float]:
    return _scalar(inputs.get("width"), "width"), _scalar(inputs.get("height"), "height")


def _draw_arcball_point(ax, case: CaseResult, kind: str) -> list[str]:
    width, height = _pixel_size(_inputs(case))
    pixel = np.array([_scalar(_inputs(case).get("x"), "x"), _scalar(_inputs(case).get("y"), "y")])
    centre, radius = _viewport(ax, width, height)
    _line(ax, *pixel, "+", color="black", markersize=8, zorder=5)
    decode = lambda value: _array(value, (3,), "value")
    expected = decode(case.expected)
    returned, problem = _returned(case, decode)
    notes = []
    for point, style, marker, what in ((expected, EXPECTED, "o", "expected"),
                                       (returned, RETURNED, "X", "returned")):
        if point is None:
            continue
        if _has_nan(point):
            notes.append(f"{what} has NaN")
            continue
        place = np.clip(_to_pixels(point, centre, radius), -width, 2 * width)
        _line(ax, *place, marker, color=style["color"], markersize=7 if marker == "o" else 5,
                fillstyle="none" if marker == "o" else "full", zorder=4)
        notes.append(f"{what} z = {point[2]:.3g}, |p| = {np.linalg.norm(point):.3g}")
    if problem:
        notes.append(problem)
    return notes


def _draw_arcball_quat(ax, case: CaseResult, kind: str) -> list[str]:
    p0 = _array(_inputs(case).get("p0"), (3,), "p0")
    p1 = _array(_inputs(case).get("p1"), (3,), "p1")
    _line(ax, np.cos(_CIRCLE), np.sin(_CIRCLE), **FAINT)
    ax.set_xlim(-1.5, 1.5)
    ax.set_ylim(-1.5, 1.5)
    for point, name in ((p0, "p0"), (p1, "p1")):
        _line(ax, point[0], point[1], "o", color=INPUT["color"], markersize=4)
        ax.text(point[0], point[1], " " + name, fontsize=_FONT, color=INPUT["color"])
    arc = np.array([(1 - s) * p0 + s * p1 for s in np.linspace(0, 1, 21)])
    arc /= np.linalg.norm(arc, axis=1, keepdims=True)
    _line(ax, arc[:, 0], arc[:, 1], **INPUT)
    decode = lambda value: _rotation_matrix("quaternion", value) @ p0
    notes = ["seen from +z; hollow: behind the ball; image of p0 under q"]
    expected = decode(case.expected)
    returned, problem = _returned(case, decode)
    for point, style in ((expected, EXPECTED), (returned, RETURNED)):
        if point is None or _has_nan(point):
            continue
        shown = np.clip(point[:2], -1.45, 1.45)
        _arrow(ax, p0[:2], shown, style)
        _line(ax, *shown, "o", color=style["color"], markersize=5,
                fillstyle="full" if point[2] >= 0 else "none", zorder=5)
    if returned is not None and _has_nan(returned):
        notes.append("returned has NaN")
    if problem:
        notes.append(problem)
    return notes


def _draw_arcball_update(ax, case: CaseResult, kind: str) -> list[str]:
    width, height = _pixel_size(_inputs(case))
    start = _array(_inputs(case).get("start"), (2,), "start")
    current = _array(_inputs(case).get("current"), (2,), "current")
    centre, radius = _viewport(ax, width, height)
    _arrow(ax, start, current, {"color": "black", "linestyle": "-", "linewidth": 1.0})
    decode = lambda value: _rotation_matrix("quaternion", value)
    notes = ["orientation seen from +z (the viewer)"]

    def triad(matrix: np.ndarray, style: dict, beside: np.ndarray | None = None) -> None:
        for k, label in enumerate("xyz"):
            column = matrix[:, k]
            if _has_nan(column):
                continue
            tip = _to_pixels(np.clip(0.8 * column, -1.5, 1.5), centre, radius)
            _arrow(ax, centre, tip, style, head=0.05)
            if beside is None or np.linalg.norm(column - beside[:, k]) >= 0.1:
                ax.text(*tip, label, fontsize=_FONT, color=style["color"])

    try:
        triad(decode(_inputs(case).get("q_down")), INPUT)
    except _Undrawable as problem:
        notes.append(f"q_down: {problem}")
    expected = decode(case.expected)
    triad(expected, EXPECTED)
    returned, problem = _returned(case, decode)
    if returned is not None:
        triad(returned, RETURNED, beside=expected)
        if _has_nan(returned):
            notes.append("returned has NaN")
    if problem:
        notes.append(problem)
    return notes


def _draw_values(ax, case: CaseResult, kind: str) -> list[str]:
    """Any other function: the two values as text."""
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    return [f"expected {_short(case.expected)}", f"returned {_short(case.returned)}"]


def _short(value: Any, limit: int = 70) -> str:
    if isinstance(value, np.ndarray) and value.dtype.kind in "biuf":
        text = np.array2string(value, precision=3, suppress_small=True, separator=", ")
    else:
        try:
            text = repr(value)
        except Exception:
            text = f"<{type(value).__name__}>"
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"


#: picture kind -> the drawer of one case's panel. The kind is a graded function's, chosen by the
#: representation of its answer (:attr:`FunctionResult.picture`), never by its name.
_CASE_DRAWERS: dict[str, Callable[[Any, CaseResult, str], list[str]]] = {
    "outcode": _draw_outcode,
    "segment": _draw_clip_line,
    "polygon": _draw_clip_polygon,
    "lock": _draw_gimbal,
    "orbit": _draw_orbit,
    "rotated_vector": _draw_vectors,
    "shortest_arc": _draw_vectors,
    "ball_point": _draw_arcball_point,
    "drag_quaternion": _draw_arcball_quat,
    "drag_update": _draw_arcball_update,
    "matrix": _draw_triads,
    "quaternion": _draw_triads,
    "view_matrix": _draw_triads,
    "euler_angles": _draw_triads,
    "axis_angle": _draw_triads,
    "values": _draw_values,
}

#: Every picture kind: one panel per case, or the interpolation paths of slerp-like functions.
PICTURES = (*_CASE_DRAWERS, "interpolation")


# --------------------------------------------------------------------------------------------
# slerp and nlerp: the paths on the sphere and the angle against t
# --------------------------------------------------------------------------------------------


class _Path:
    """The interpolation cases that share one pair (q0, q1), sorted by t."""

    def __init__(self, q0: np.ndarray, q1: np.ndarray):
        self.q0, self.q1 = q0, q1
        self.t: list[np.ndarray] = []
        self.expected: list[np.ndarray] = []
        self.returned: list[np.ndarray] = []
        self.labels: list[str] = []
        self.failed = False
        self.problems: list[str] = []

    def add(self, case: CaseResult) -> None:
        t = np.atleast_1d(_array(_inputs(case).get("t"), None, "t")).ravel()
        expected = _array(case.expected, None, "expected").reshape(-1, 4)
        if len(expected) != len(t):
            raise _Undrawable("expected does not match t")
        returned, problem = _returned(
            case, lambda value: _array(value, np.shape(case.expected), "value").reshape(-1, 4))
        if returned is None:
            returned = np.full_like(expected, np.nan)
            self.problems.append(f"{_label(case)}: {problem}")
        elif _has_nan(returned):
            self.problems.append(f"{_label(case)}: returned has NaN")
        else:
            self.problems += [f"{_label(case)}: {n}" for n in _norm_notes(returned)]
        self.t.append(t)
        self.expected.append(expected)
        self.returned.append(returned)
        self.labels.append(_label(case))
        self.failed = self.failed or not case.passed

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        t = np.concatenate(self.t)
        order = np.argsort(t, kind="stable")
        return t[order], np.vstack(self.expected)[order], np.vstack(self.returned)[order]


def _paths(cases: list[CaseResult]) -> tuple[list[_Path], list[str]]:
    paths: dict[tuple, _Path] = {}
    problems = []
    for case in cases:
        try:
            q0 = _array(_inputs(case).get("q0"), (4,), "q0")
            q1 = _array(_inputs(case).get("q1"), (4,), "q1")
            key = tuple(np.round(np.concatenate([q0, q1]), 9))
            path = paths.setdefault(key, _Path(q0, q1))
            path.add(case)
        except _Undrawable as problem:
            problems.append(f"{_label(case)}: {problem}")
    return list(paths.values()), problems


def _angle_from(q0: np.ndarray, quats: np.ndarray) -> np.ndarray:
    """Rotation angle in degrees between q0 and each row (q ≡ −q)."""
    norms = np.linalg.norm(quats, axis=1) * np.linalg.norm(q0)
    cosine = np.abs(quats @ q0) / np.where(norms > 0, norms, np.nan)
    return np.degrees(2.0 * np.arccos(np.clip(cosine, 0.0, 1.0)))


def _along_sphere(points: np.ndarray, steps: int = 16) -> np.ndarray:
    """Unit vectors joined by arcs of the sphere: each gap filled with ``steps`` points.

    Two neighbours exactly opposite have no one arc between them; their gap stays a chord.
    """
    if len(points) < 2:
        return points
    rows = [points[:1]]
    s = np.linspace(0.0, 1.0, steps + 1)[1:, None]
    for a, b in zip(points[:-1], points[1:]):
        mixed = (1 - s) * a + s * b
        lengths = np.linalg.norm(mixed, axis=1, keepdims=True)
        rows.append(np.where(lengths > 1e-9, mixed / np.where(lengths > 0, lengths, 1.0), mixed))
    return np.vstack(rows)


def _reference_vector(path: _Path) -> np.ndarray:
    """The world axis whose path between q0 and q1 is longest, so that the path is visible."""
    begin, end = _rotation_matrix("quaternion", _unit(path.q0)), _rotation_matrix("quaternion", _unit(path.q1))
    moves = np.linalg.norm(end - begin, axis=0)
    return np.eye(3)[int(np.argmax(moves))]


def _draw_interpolation(fig, function_result: FunctionResult, selected: list[CaseResult],
                        boxes: list[list[float]]) -> list[str]:
    """Two panels: the reference vector's path on the sphere, and the angle from q0 against t."""
    paths, problems = _paths(selected)
    paths.sort(key=lambda path: not path.failed)
    paths = paths[:2]
    sphere = _panel(fig, boxes[0])
    angle = _panel(fig, boxes[1], ticks=True)
    _scene_3d(sphere)
    names = []
    top = 10.0
    for index, path in enumerate(paths):
        t, expected, returned = path.arrays()
        fade = 1.0 if index == 0 or path.failed else 0.45
        vector = _reference_vector(path)
        ends = _project(np.array([_rotation_matrix("quaternion", _unit(q)) @ vector for q in (path.q0, path.q1)]))
        _line(sphere, *ends.T, "o", color=INPUT["color"], markersize=3)
        for quats, style, marker in ((expected, EXPECTED, "o"), (returned, RETURNED, "x")):
            finite = ~np.isnan(quats).any(axis=1)
            if not finite.any():
                continue
            norms = np.linalg.norm(quats[finite], axis=1)
            unit = quats[finite] / np.where(norms > 0, norms, 1.0)[:, None]
            trace = np.array([_rotation_matrix("quaternion", q) @ vector for q in unit])
            # Along the sphere between samples, not straight through it: samples far apart
            # (a long way round) would otherwise be joined by chords through the centre.
            _line(sphere, *_project(_along_sphere(trace)).T, alpha=fade, **style)
            _line(sphere, *_project(trace).T, marker, markersize=3, alpha=fade,
                  **{**style, "linestyle": "none"})
            degrees = _angle_from(path.q0, quats[finite])
            _line(angle, t[finite], degrees, marker, markersize=3, alpha=fade, **style)
            top = max(top, float(np.nanmax(degrees, initial=0.0)))
        # The straight line of constant angular speed from q0 to q1 the short way.
        full = float(_angle_from(path.q0, path.q1[None, :])[0])
        _line(angle, [0, 1], [0, full], **FAINT, zorder=0)
        names.append(("failed: " if path.failed else "passed: ") + ", ".join(path.labels[:3])
                     + (" …" if len(path.labels) > 3 else ""))
        problems += path.problems
    sphere.set_title("path of one axis on the sphere", fontsize=_FONT + 0.5, pad=2, y=1.0)
    angle.set_title("angle from q0 (degrees) against t", fontsize=_FONT + 0.5, pad=2, y=1.0)
    all_t = np.concatenate([np.concatenate(p.t) for p in paths]) if paths else np.array([0.0, 1.0])
    t_low, t_high = min(0.0, float(np.nanmin(all_t))), max(1.0, float(np.nanmax(all_t)))
    angle.set_xlim(t_low - 0.05, t_high + 0.05)
    angle.set_ylim(0, min(top, 360.0) * 1.08)
    # Fixed ticks: the automatic locator and its labels would cost more than the whole panel.
    angle.set_xticks(sorted({t_low, 0.5, t_high}))
    angle.set_yticks([0, round(min(top, 360.0))])
    _note(sphere, names + problems[:3], top=False)
    return []


# --------------------------------------------------------------------------------------------
# The figure
# --------------------------------------------------------------------------------------------


def _label(case: CaseResult) -> str:
    return case.case_id.split("/", 1)[-1]


#: Pickled blank figures by layout (size, panel boxes, matplotlib's settings): see _blank_figure.
_BLANK_FIGURES: dict = {}


def _blank_figure(size: tuple[float, float], boxes: list[list[float]]) -> Figure:
    """A new figure of ``size`` inches on an Agg canvas with a blank panel at each of ``boxes``.

    Making a panel (an ``Axes``, with its axes, ticks and titles) is most of the time it takes to
    lay out a picture, and a panel is made the same way every time; so each layout is made once,
    pickled, and every figure of that layout is a copy unpickled from it, a third of the time.
    The layout's key holds matplotlib's settings, so a changed style makes a new one. The panels
    wait in ``fig._blank_panels`` (by box) for :func:`_panel`.
    """
    import pickle
    from matplotlib import rcParams

    key = (tuple(size), tuple(map(tuple, boxes)), hash(repr(dict.items(rcParams))))
    blob = _BLANK_FIGURES.get(key)
    if blob is None:
        fig = Figure(figsize=size, dpi=DPI)
        fig._blank_panels = {}
        for box in boxes:
            ax = fig.add_axes(box)
            ax.set_aspect("equal", adjustable="box")
            ax.set_axis_off()
            # An axis that is off draws no ticks, yet making the panel made two per axis (to
            # clip them): dropped, they are three fifths less to unpickle. They are made again
            # only if something asks for them, and then as matplotlib makes them.
            for axis in (ax.xaxis, ax.yaxis):
                vars(axis).pop("majorTicks", None)
                vars(axis).pop("minorTicks", None)
            fig._blank_panels[tuple(box)] = ax
        if len(_BLANK_FIGURES) >= 32:             # a few layouts are drawn; stay small
            _BLANK_FIGURES.clear()
        blob = _BLANK_FIGURES[key] = pickle.dumps(fig)
    fig = pickle.loads(blob)
    FigureCanvasAgg(fig)
    return fig


def _panel(fig, box: list[float], ticks: bool = False):
    ax = None if ticks else getattr(fig, "_blank_panels", {}).pop(tuple(box), None)
    if ax is not None:
        return ax
    ax = fig.add_axes(box)
    if ticks:
        ax.tick_params(labelsize=_FONT - 1, length=2, pad=1)
    else:
        ax.set_aspect("equal", adjustable="box")
        ax.set_axis_off()
    return ax


def _case_title(case: CaseResult) -> str:
    verdict = "passed" if case.passed else case.status
    seen = "visible" if case.visible else "hidden"
    # A bit code or a yes-or-no answer is right or wrong: a size of its error means nothing.
    discrete = isinstance(case.expected, (bool, int, np.integer, np.bool_))
    size = f" · error {case.error:.2g}" if isinstance(case.error, (int, float)) and not (
        case.passed or discrete) and np.isfinite(case.error) else ""
    return f"{_label(case)}\n{verdict} · {seen}{size}"


def _draw_case(fig, box: list[float], case: CaseResult, kind: str) -> None:
    ax = _panel(fig, box)
    ax.set_title(_case_title(case), fontsize=_FONT + 0.5, pad=2, y=1.0,
                 color="#333333" if case.passed else "#b22222")
    drawer = _CASE_DRAWERS.get(kind, _draw_values)
    try:
        notes = drawer(ax, case, kind)
    except _Undrawable as problem:
        notes = [f"cannot draw: {problem}"]
    except Exception as problem:  # a picture must never stop the feedback
        notes = [f"cannot draw: {type(problem).__name__}: {problem}"]
    _note(ax, [n for n in notes if n])


def _draw_text_cases(fig, box: list[float], cases: list[CaseResult]) -> None:
    """Bad-input cases as text: what should have been raised and what happened."""
    ax = _panel(fig, box)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    failed = sum(not c.passed for c in cases)
    ax.set_title(f"bad input: {failed} of {len(cases)} failed", fontsize=_FONT + 0.5, pad=2, y=1.0,
                 color="#b22222" if failed else "#333333")
    lines = []
    for case in sorted(cases, key=lambda c: c.passed)[:5]:
        happened = case.message or ("raised it" if case.passed else f"returned {_short(case.returned, 30)}")
        lines.append(f"{_label(case)}: should raise {case.raises}; {happened}")
    if len(cases) > 5:
        lines.append(f"… and {len(cases) - 5} more")
    _note(ax, lines, top=True)


def _select(cases: list[CaseResult], room: int) -> list[CaseResult]:
    """Failed cases first, then one passed case for context when there is room."""
    failed = [c for c in cases if not c.passed]
    passed = [c for c in cases if c.passed]
    if failed and passed and room >= 2:
        return failed[: room - 1] + passed[:1]
    return (failed + passed)[:room] if failed else passed[: min(room, 2)]


def figure_for(function_result: FunctionResult, visible_only: bool = False) -> Figure | None:
    """The comparison picture of one function's cases: expected against returned.

    Parameters
    ----------
    function_result : FunctionResult
        One graded function with its cases.
    visible_only : bool
        The cases are the visible ones only (``check()``): the title counts visible cases and
        gives no points, which only the grader's full set of cases earns.

    Returns
    -------
    matplotlib.figure.Figure or None
        A figure on an Agg canvas of at most :data:`MAX_PANELS` panels (about
        ``2.2 × panels`` by 2.6 inches at 110 dpi), or ``None`` when the function has no cases
        or no picture kind (a concept question).
        Values that cannot be drawn are described in the panels; this function does not raise
        on anything a submission returned.
    """
    cases = list(function_result.cases)
    if not cases or function_result.picture is None:
        return None
    # Overflow and NaN in a submission's numbers are expected here; they are reported in the
    # panels, so NumPy's warnings about them would only be noise (errstate is thread-local).
    with np.errstate(all="ignore"), rc_context(_TEXT_AS_WRITTEN):
        return _figure(function_result, cases, visible_only)


def _figure(function_result: FunctionResult, cases: list[CaseResult],
            visible_only: bool = False) -> Figure:
    bad_input = [c for c in cases if c.raises is not None]
    drawable = [c for c in cases if c.raises is None]
    show_text = bool(bad_input) and (any(not c.passed for c in bad_input) or not drawable)
    interpolation = function_result.picture == "interpolation" and bool(drawable)
    if interpolation:
        selected = [c for c in drawable if not c.passed] + [c for c in drawable if c.passed]
        panels = 2 + show_text
    else:
        selected = _select(drawable, MAX_PANELS - show_text)
        panels = len(selected) + show_text

    gap = 0.04 / max(panels, 1)
    width = (1.0 - gap * (panels + 1)) / panels
    left_margin = 0.05 if interpolation else 0.0
    boxes = [[gap + i * (width + gap) + left_margin * (i < 2), 0.12,
              width - left_margin * (i < 2), 0.68] for i in range(panels)]
    fig = _blank_figure((PANEL_WIDTH_IN * max(panels, 1.6), FIGURE_HEIGHT_IN), boxes)

    failed = sum(not c.passed for c in cases)
    if visible_only:
        # No points: they come from all the cases, when graded (check()'s table says so). A
        # longer title ran off both sides of a two-panel picture.
        title = f"{function_result.function}: {failed} of {len(cases)} visible cases failed"
    else:
        title = (f"{function_result.function}: {failed} of {len(cases)} cases failed · "
                 f"{function_result.score:.3g}/{function_result.points:.3g} points")
    fig.suptitle(title, fontsize=_FONT + 2, y=0.985, color="#b22222" if failed else "#222222")
    if interpolation:
        try:
            _draw_interpolation(fig, function_result, selected, boxes)
        except Exception as problem:  # a picture must never stop the feedback
            _note(fig.axes[0] if fig.axes else _panel(fig, boxes[0]),
                  [f"cannot draw: {type(problem).__name__}: {problem}"])
    else:
        for box, case in zip(boxes, selected):
            _draw_case(fig, box, case, function_result.picture or "values")
    if show_text:
        _draw_text_cases(fig, boxes[-1], bad_input)
    _key(fig, filled=function_result.picture in ("polygon", "outcode"))
    for unused in fig._blank_panels.values():   # a panel that an exception left undrawn
        unused.remove()
    fig._blank_panels.clear()
    return fig


def _key(fig: Figure, filled: bool = False) -> None:
    """The figure's legend, laid out by hand: a full legend costs a third of the drawing time.

    With ``filled`` (clipped polygons and outcode regions, drawn as areas) expected and returned
    are shown as the picture draws them: a tinted region, the returned one hatched.
    """
    inch = 1.0 / fig.get_figwidth()
    height = 1.0 / fig.get_figheight()
    x = 0.5 - 1.55 * inch
    for name, style in (("expected", EXPECTED), ("returned", RETURNED), ("input", INPUT)):
        if filled and style is not INPUT:
            fig.add_artist(Rectangle((x, 0.045 - 0.06 * height), 0.35 * inch, 0.12 * height,
                                     transform=fig.transFigure, facecolor=style["color"],
                                     alpha=0.2, hatch="////" if style is RETURNED else None,
                                     edgecolor="none"))
        fig.add_artist(Line2D([x, x + 0.35 * inch], [0.045, 0.045], transform=fig.transFigure,
                              **style))
        fig.text(x + 0.42 * inch, 0.045, name, fontsize=_FONT, va="center", color="#333333")
        x += 1.1 * inch


class _TextImageRenderer(RendererAgg):
    """An Agg renderer that keeps the bitmap of every text it has drawn, and draws it again
    from there.

    Agg draws a text by asking FreeType for each glyph's outline and rasterising it, every time:
    in these text-heavy pictures that is a third of the drawing, and the same tick labels, legend
    entries and titles come back in picture after picture. A text's bitmap depends only on its
    characters, its font (the FreeType face, which matplotlib makes once per font files,
    hinting factor and kerning factor), its size, the dpi, the hinting flag and anti-aliasing;
    all of these are the key, so a kept bitmap is the one Agg would draw, pixel for pixel. Its
    angle is applied when the bitmap is placed, as Agg does. The kept bitmaps are shared by the
    renderers of one thread (FreeType faces are per thread) and bounded in number and bytes:
    a text a submission returned can be long, and is drawn as well, just not kept.
    """

    #: At most this many texts are kept, of at most this many bytes in all; then the store
    #: restarts. A tick label's bitmap is about a hundred bytes, a title's a few thousand.
    MAX_TEXTS = 4096
    MAX_BYTES = 8 << 20
    _kept = threading.local()

    def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
        if ismath:
            return super().draw_text(gc, x, y, s, prop, angle, ismath, mtext)
        images = getattr(self._kept, "images", None)
        if images is None:
            images = self._kept.images = {}
            self._kept.bytes = 0
        font = self._prepare_font(prop)           # the face, cleared and set to the text's size
        flags = get_hinting_flag()
        antialiased = gc.get_antialiased()
        key = (s, font, prop.get_size_in_points(), self.dpi, flags, antialiased)
        kept = images.get(key)
        if kept is None:
            font.set_text(s, 0, flags=flags)
            font.draw_glyphs_to_bitmap(antialiased=antialiased)
            xo, yo = font.get_bitmap_offset()
            kept = (np.array(font.get_image()), font.get_descent() / 64.0, xo / 64.0, yo / 64.0)
            size = kept[0].nbytes
            if size <= self.MAX_BYTES // 64:
                if len(images) >= self.MAX_TEXTS or self._kept.bytes + size > self.MAX_BYTES:
                    images.clear()
                    self._kept.bytes = 0
                images[key] = kept
                self._kept.bytes += size
        image, descent, xo, yo = kept
        # As RendererAgg.draw_text: the descent turns with the text.
        x = round(x + xo + descent * sin(radians(angle)))
        y = round(y + yo + descent * cos(radians(angle)))
        self._renderer.draw_text_image(image, x, y + 1, angle, gc)


class _ReusedRendererCanvas(FigureCanvasAgg):
    """An Agg canvas that draws on one renderer per picture size and thread, kept between figures.

    A new figure otherwise gets a new renderer: a fresh pixel buffer, and an empty cache of text
    sizes (matplotlib keys it by renderer), so the same titles and labels are measured again for
    every picture. The buffer is cleared before each draw; a figure's pixels are only read right
    after its own draw (:func:`png_bytes`), before another figure can draw on the same renderer.
    """

    _renderers = threading.local()

    def get_renderer(self):
        w, h = self.get_width_height(physical=True)
        key = (w, h, self.figure.dpi)
        kept = getattr(self._renderers, "by_size", None)
        if kept is None:
            kept = self._renderers.by_size = {}
        renderer = kept.get(key)
        if renderer is None:
            if len(kept) >= 8:            # a few sizes are drawn (1 to 3 panels); stay small
                kept.clear()
            renderer = kept[key] = _TextImageRenderer(w, h, self.figure.dpi)
        self.renderer, self._lastKey = renderer, key
        return renderer


#: Every text drawn as written, set while a figure is made and while it is drawn (tick labels
#: are made then). The kit's own texts hold no ``$``, so a ``$`` came from a submission
#: (``"$x^^2$"``), and mathtext must not parse it: it raises at render time on broken TeX.
_TEXT_AS_WRITTEN = {"text.parse_math": False, "text.usetex": False}

#: Glyphs drawn as their outlines are, without FreeType's autohinter: the autohinter is about a
#: third of the drawing time of these text-heavy pictures, and at their 7-9 point sizes the text
#: reads as well without it.
_PNG_RC = {"text.hinting": "no_hinting", **_TEXT_AS_WRITTEN}


def png_bytes(fig: Figure) -> bytes:
    """The figure as PNG bytes (Agg), at the figure's own size and dpi."""
    if not isinstance(fig.canvas, _ReusedRendererCanvas):
        _ReusedRendererCanvas(fig)
    buffer = io.BytesIO()
    with rc_context(_PNG_RC):
        # Level 2 makes files as small as the default 6 for these flat pictures, in less time.
        fig.savefig(buffer, format="png", dpi=fig.dpi, pil_kwargs={"compress_level": 2})
    return buffer.getvalue()


def _file_part(name: str) -> str:
    """A name safe as part of a file name: letters, digits, ``_`` and ``-`` only."""
    return re.sub(r"[^A-Za-z0-9_-]+", "_", name).strip("_") or "unnamed"


def pictured(result: AssignmentResult) -> list[FunctionResult]:
    """The functions whose comparison picture the feedback shows: the one rule, everywhere.

    Those that lost credit and have a picture kind: their picture sets what came back beside
    what was expected. A picture of a function with full marks would show the two on top of
    each other, and concept questions have nothing to draw. ``grade --html``, ``grade --figures-
    dir`` and ``grade-class`` all draw exactly these.
    """
    return [f for f in result.functions
            if f.cases and f.picture is not None and not f.full_credit]


def draw(result: AssignmentResult) -> dict[str, bytes]:
    """The pictures of the :func:`pictured` functions as PNG bytes, by function name.

    A picture that cannot be drawn is left out; it never stops the feedback.
    """
    figures = {}
    for function_result in pictured(result):
        try:
            fig = figure_for(function_result)
            if fig is not None:
                figures[function_result.function] = png_bytes(fig)
        except Exception:  # noqa: BLE001 - a picture must never stop the feedback
            continue
    return figures


def save_figures(result: AssignmentResult, out_dir: str | os.PathLike) -> dict[str, Path]:
    """Draw the :func:`pictured` functions' PNGs into ``out_dir``.

    Parameters
    ----------
    result : AssignmentResult
    out_dir : str or PathLike
        Created if missing. Files are named ``<assignment>-<function>.png``.

    Returns
    -------
    dict of str to Path
        Function name -> the PNG written.
    """
    folder = Path(out_dir)
    folder.mkdir(parents=True, exist_ok=True)
    written = {}
    for name, png in draw(result).items():
        path = folder / f"{_file_part(result.assignment)}-{_file_part(name)}.png"
        path.write_bytes(png)
        written[name] = path
    return written
