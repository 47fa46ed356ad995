"""The pictures the assignment notebooks draw of what their cells computed.

A notebook cell computes (it calls the student's functions, in plain sight) and hands the
results to one of these functions, which only draws them. While grading nothing is drawn: the
grader runs every cell of every submission, and a figure that nobody sees costs it more than
the rest of such a cell.

Each function returns a matplotlib figure that shows itself as PNG when it is a cell's last
value (built without pyplot, so no figure is left open), or ``None`` while grading.
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence

import numpy as np

from ._env import grading

__all__ = ["chord_picture", "clipped_polygon_picture", "clipped_segments_picture",
           "ndc_picture", "turn_rate_picture"]


def _not_while_grading(draw):
    """``draw``, which returns ``None`` instead of drawing while grading."""
    @functools.wraps(draw)
    def picture(*args, **kwargs):
        return None if grading() else draw(*args, **kwargs)

    return picture


def _figure(figsize):
    from .render import _shown_figure

    return _shown_figure(figsize=figsize)


def _window_outline(ax, window, **style) -> None:
    from matplotlib.patches import Rectangle

    xmin, ymin, xmax, ymax = (float(v) for v in window)
    ax.add_patch(Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, **style))


def _window_axes(window):
    """A figure with one panel and the clip window drawn in it."""
    figure = _figure((5, 4))
    ax = figure.subplots()
    _window_outline(ax, window, fill=False, lw=2)
    return figure, ax


# -- clipping ----------------------------------------------------------------------------------

@_not_while_grading
def clipped_segments_picture(window, segments, visible, title: str | None = None):
    """Segments in grey and the parts a line clipper kept, drawn thick.

    Parameters
    ----------
    window : (xmin, ymin, xmax, ymax)
    segments : array_like, shape (n, 2, 2)
        Each segment's two ends ``(x, y)``.
    visible : sequence of n (2, 2) arrays or None
        What the clipper returned for each segment: its visible part, or ``None``.
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    figure, ax = _window_axes(window)
    for segment, part in zip(np.asarray(segments, dtype=float), visible):
        ax.plot(*np.transpose(segment), color="0.75", lw=1)
        if part is not None:
            ax.plot(*np.transpose(np.asarray(part, dtype=float)), lw=3)
    ax.set_aspect("equal")
    ax.set_title(title or "clip_line: grey the segments, colour the visible parts")
    return figure


@_not_while_grading
def clipped_polygon_picture(window, polygon, clipped):
    """A polygon in grey and what a polygon clipper made of it, filled, with its vertices.

    Parameters
    ----------
    window : (xmin, ymin, xmax, ymax)
    polygon : array_like, shape (n, 2)
        The input's vertices in order.
    clipped : array_like, shape (m, 2)
        The clipper's vertices in order (``m = 0``: nothing left).

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    figure, ax = _window_axes(window)
    ax.fill(*np.transpose(np.asarray(polygon, dtype=float)), color="0.85", label="input")
    clipped = np.asarray(clipped, dtype=float)
    if len(clipped):
        ax.fill(*clipped.T, alpha=0.6, label="clipped")
        ax.plot(*clipped[[*range(len(clipped)), 0]].T, "k.-", lw=1)
    ax.set_aspect("equal")
    ax.legend(loc="lower right")
    return figure


@_not_while_grading
def ndc_picture(clipped_ndc, divided_first, names: str = "ABC"):
    """A triangle in normalised device coordinates (x against z), clipped first and divided
    first, over the square ``[-1, 1]²`` of the view volume.

    Parameters
    ----------
    clipped_ndc : array_like, shape (m, 3)
        The clipped polygon's vertices after the divide by w.
    divided_first : array_like, shape (k, 3)
        The input's vertices divided by w without clipping (a vertex behind the eye lands
        on the wrong side); labelled with ``names``.

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    clipped_ndc = np.asarray(clipped_ndc, dtype=float)
    divided_first = np.asarray(divided_first, dtype=float)
    figure = _figure((5.5, 4.5))
    ax = figure.subplots()
    _window_outline(ax, (-1, -1, 1, 1), color="0.92", zorder=0)
    ax.fill(*clipped_ndc[:, [0, 2]].T, color="tab:blue", alpha=0.4, label="clipped, then divided")
    closed = divided_first[[*range(len(divided_first)), 0]]
    ax.plot(*closed[:, [0, 2]].T, "--", color="tab:red", label="divided first")
    for name, point in zip(names, divided_first):
        ax.annotate(name + "′", point[[0, 2]], textcoords="offset points", xytext=(5, 4),
                    color="tab:red")
    ax.set_xlim(-1.8, 1.8)
    ax.set_ylim(-1.3, 2.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x / w")
    ax.set_ylabel("z / w  (−1: near, +1: far)")
    ax.set_title("NDC: the view volume is the square [−1, 1]²")
    ax.legend(loc="upper left", fontsize=8)
    return figure


# -- interpolation -----------------------------------------------------------------------------

@_not_while_grading
def chord_picture(ts, lerp_points, nlerp_points, slerp_points, nlerp_turn, slerp_turn):
    """Lerp, nlerp and slerp at equal steps of t in the plane of the two keys, and the angle
    each has turned against t.

    Parameters
    ----------
    ts : array_like, shape (n,)
    lerp_points, nlerp_points, slerp_points : array_like, shape (n, 2)
        The interpolated points in the plane of q0 and q1 (q0 along the first axis).
    nlerp_turn, slerp_turn : array_like, shape (n,)
        The turn from q0, in radians.

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    ts = np.asarray(ts, dtype=float)
    figure = _figure((10, 4.2))
    ax, ax_angle = figure.subplots(1, 2)
    arc = np.linspace(0, np.pi / 2, 100)
    ax.plot(np.cos(arc), np.sin(arc), color="0.8", lw=1)
    ax.plot(*np.asarray(lerp_points, dtype=float).T, "o-", label="lerp: the chord, not unit")
    ax.plot(*(np.asarray(nlerp_points, dtype=float) * 1.04).T, "s",
            label="nlerp: normalised, uneven steps")
    ax.plot(*(np.asarray(slerp_points, dtype=float) * 1.08).T, "^",
            label="slerp: even steps on the arc")
    ax.set_aspect("equal")
    ax.set_title("equal steps of t, in the plane of q0 and q1")
    ax.legend(loc="lower left", fontsize=8)
    ax_angle.plot(ts, np.degrees(nlerp_turn), "s-", label="nlerp (lerp normalised)")
    ax_angle.plot(ts, np.degrees(slerp_turn), "^-", label="slerp")
    ax_angle.set_xlabel("t")
    ax_angle.set_ylabel("turn from q0 (degrees)")
    ax_angle.set_title("angle turned against t")
    ax_angle.legend()
    return figure


def step_turns(path) -> np.ndarray:
    """The turn (radians) between successive orientations of ``path``, shape (n, 4) -> (n - 1,).

    q and −q are one orientation: the turn is ``2 arccos |q_i · q_{i+1}|`` of the normalised
    quaternions.
    """
    path = np.asarray(path, dtype=float)
    path = path / np.linalg.norm(path, axis=1, keepdims=True)
    dots = np.abs(np.sum(path[1:] * path[:-1], axis=1))
    return 2 * np.arccos(np.clip(dots, 0.0, 1.0))


@_not_while_grading
def turn_rate_picture(paths: Mapping[str, Sequence], samples_per_segment: int):
    """The turn per step along paths of orientations through the same keys.

    Parameters
    ----------
    paths : mapping of str to array_like, shape (n, 4)
        Label -> the orientations (unit quaternions ``[x, y, z, w]``) along the path, with
        ``samples_per_segment`` steps from one key to the next.
    samples_per_segment : int

    Returns
    -------
    matplotlib.figure.Figure or None
    """
    figure = _figure((7, 3.5))
    ax = figure.subplots()
    for label, path in paths.items():
        turns = step_turns(path)
        ax.plot(np.arange(len(turns)) / samples_per_segment, np.degrees(turns), label=label)
    ax.set_xlabel("segment")
    ax.set_ylabel("turn per step (degrees)")
    ax.set_title("turn rate: slerp jumps at the keys, squad changes smoothly")
    ax.legend()
    return figure
