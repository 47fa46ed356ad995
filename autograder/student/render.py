"""Small, fast pictures for the widgets: a turned model, a camera view, a gimbal.

Everything is drawn with matplotlib's Agg canvas on a figure the size of the picture in pixels,
with a hand-rolled projection instead of ``mplot3d`` (a frame takes a few milliseconds, so a drag
stays smooth). Two scenes:

* :func:`arcball_model` — a cube with a colour per face and an axis triad, seen orthographically
  down the viewer's -z, as the arcball sees it (x right, y up, z towards the viewer);
* :func:`house_scene` — a house with a door on its +z side, the world axes and a ground grid,
  seen in perspective through a ``look_at`` view matrix.

Colours follow the usual habit: x red, y green, z blue.
"""

from __future__ import annotations

import functools
import io
from dataclasses import dataclass, field

import numpy as np

AXIS_COLOURS = {"x": "#d62728", "y": "#2ca02c", "z": "#1f77b4"}
_LIGHT = np.array([0.35, 0.5, 1.0]) / np.linalg.norm([0.35, 0.5, 1.0])


@dataclass
class Model:
    """Coloured faces and segments in model coordinates.

    Attributes
    ----------
    faces : list of (k, 3) arrays
        Planar polygons, counter-clockwise seen from outside (their normal points out).
    face_colours : list of str
    segments : list of (2, 3) arrays
        Lines drawn with the faces, sorted with them by depth (the axes).
    segment_colours : list of str
    grid : list of (2, 3) arrays
        Lines drawn first, behind everything (the ground).
    decals : list of (int, (k, 3) array, str)
        Polygons lying on a face (its index, the polygon, its colour), drawn just after it.
    """

    faces: list = field(default_factory=list)
    face_colours: list = field(default_factory=list)
    segments: list = field(default_factory=list)
    segment_colours: list = field(default_factory=list)
    grid: list = field(default_factory=list)
    decals: list = field(default_factory=list)


def _box(lo, hi) -> list[np.ndarray]:
    """The six faces of an axis-aligned box, outward normals: +x, -x, +y, -y, +z, -z."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    return [np.array(face, dtype=float) for face in (
        [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)],
        [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)],
        [(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)],
        [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)],
        [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],
        [(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)],
    )]


def arcball_model() -> Model:
    """A cube of half-size 0.45 with a colour per face and the model's axes poking out.

    The +x face is red, +y green, +z blue, and the opposite faces are paler versions, so every
    orientation can be read off the picture. All of it fits inside the unit ball.
    """
    faces = _box((-0.45, -0.45, -0.45), (0.45, 0.45, 0.45))
    colours = ["#d62728", "#f2b8b8", "#2ca02c", "#b9e3b9", "#1f77b4", "#b3d1ea"]
    # The axes start on the faces, so that an axis pointing away is hidden behind the cube.
    segments = [np.array([axis * 0.45, axis * 0.95]) for axis in np.eye(3)]
    return Model(faces, colours, segments, list(AXIS_COLOURS.values()))


def house_scene() -> Model:
    """A house centred on the origin (door on +z), the world axes and a ground grid on y = 0."""
    faces = _box((-0.8, 0.0, -0.6), (0.8, 1.0, 0.6))
    colours = ["#e9c46a", "#e9c46a", "#e9c46a", "#8d6e63", "#f4a261", "#e9c46a"]
    del faces[2], colours[2]                      # the roof covers the top
    ridge_lo, ridge_hi = np.array([-0.8, 1.6, 0.0]), np.array([0.8, 1.6, 0.0])
    faces += [
        np.array([(-0.8, 1.0, 0.6), (0.8, 1.0, 0.6), ridge_hi, ridge_lo]),       # roof, front
        np.array([(0.8, 1.0, -0.6), (-0.8, 1.0, -0.6), ridge_lo, ridge_hi]),     # roof, back
        np.array([(0.8, 1.0, 0.6), (0.8, 1.0, -0.6), ridge_hi]),                 # gable, +x
        np.array([(-0.8, 1.0, -0.6), (-0.8, 1.0, 0.6), ridge_lo]),               # gable, -x
    ]
    colours += ["#b23a48", "#b23a48", "#e9c46a", "#e9c46a"]
    front = 3                                     # the +z wall, after deleting the top
    door = (front, np.array([(-0.2, 0.0, 0.6), (0.2, 0.0, 0.6), (0.2, 0.6, 0.6),
                             (-0.2, 0.6, 0.6)]), "#5d4037")
    # The world axes leave the house where they cross its walls and roof.
    segments = [np.array([start * axis, 2.0 * axis]) for start, axis in zip((0.8, 1.6, 0.6),
                                                                           np.eye(3))]
    ticks = np.linspace(-3, 3, 7)
    grid = [np.array([(t, 0, -3), (t, 0, 3)]) for t in ticks]
    grid += [np.array([(-3, 0, t), (3, 0, t)]) for t in ticks]
    return Model(faces, colours, segments, list(AXIS_COLOURS.values()), grid, [door])


def _shade(colour: str, normal: np.ndarray) -> str:
    """``colour`` lit from :data:`_LIGHT` on a face with unit ``normal``, as ``#rrggbb``."""
    from matplotlib.colors import to_hex, to_rgb

    light = 0.55 + 0.45 * max(0.0, float(normal @ _LIGHT))
    return to_hex(tuple(min(1.0, c * light) for c in to_rgb(colour)))


# A picture is a list of shapes in pixels, drawn in order (the painter's algorithm): dicts of
# plain numbers and strings, so that the same list is drawn here with matplotlib (the PNG of a
# replay, a widget's still) and in the browser on a canvas (the widgets' live frames). Widths are
# in points, 1/72 inch, on a picture of 100 pixels per inch.
#
#   {"kind": "circle", "centre": [x, y], "radius": r, "fill", "stroke", "width", "dashed"}
#   {"kind": "polygon", "points": [[x, y], ...], "fill", "stroke", "width"}   (closed)
#   {"kind": "line", "points": [[x, y], ...], "stroke", "width"}              (open)
#   {"kind": "text", "at": [x, y], "lines": [...], "colour", "size"}          (centred, monospace)


def _polygon(points: np.ndarray, fill: str, stroke: str, width: float) -> dict:
    return {"kind": "polygon", "points": np.round(points, 3).tolist(), "fill": fill,
            "stroke": stroke, "width": width}


def _line(points: np.ndarray, stroke: str, width: float) -> dict:
    return {"kind": "line", "points": np.round(points, 3).tolist(), "stroke": stroke,
            "width": width}


class Canvas:
    """A reusable Agg figure exactly ``width`` x ``height`` pixels that draws lists of shapes.

    Parameters
    ----------
    width, height : int
        The picture's size in pixels; x grows to the right and y downwards, as in the browser.
    """

    def __init__(self, width: int, height: int):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.width, self.height = int(width), int(height)
        self.figure = Figure(figsize=(self.width / 100, self.height / 100), dpi=100)
        FigureCanvasAgg(self.figure)
        self.axes = self.figure.add_axes((0, 0, 1, 1))
        self.axes.set_axis_off()

    def clear(self):
        """Empty the picture, keeping the pixel coordinates."""
        self.axes.cla()
        self.axes.set_axis_off()
        self.axes.set_xlim(0, self.width)
        self.axes.set_ylim(self.height, 0)

    def draw(self, shapes: list[dict]) -> None:
        """Replace the picture by ``shapes`` (see the list format above), drawn in order.

        Runs of polygons and lines go into one collection each, in order, which draws a frame in
        a few milliseconds.
        """
        from matplotlib.collections import PolyCollection
        from matplotlib.patches import Circle

        self.clear()
        run: list[dict] = []
        order = iter(range(1, len(shapes) + 2))     # zorder: the list's order, whatever kind

        def flush():
            if run:
                # Polygons arrive closed by repeating their first point, so that open lines can
                # share the collection (unfilled: "none").
                self.axes.add_collection(PolyCollection(
                    [s["points"] for s in run], closed=False, zorder=next(order),
                    facecolors=[s.get("fill") or "none" for s in run],
                    edgecolors=[s["stroke"] or "none" for s in run],
                    linewidths=[s["width"] for s in run]))
                run.clear()

        for shape in shapes:
            kind = shape["kind"]
            if kind == "polygon":
                run.append({**shape, "points": shape["points"] + shape["points"][:1]})
            elif kind == "line":
                run.append({**shape, "fill": None})
            else:
                flush()
                if kind == "circle":
                    self.axes.add_patch(Circle(
                        shape["centre"], shape["radius"], facecolor=shape["fill"],
                        edgecolor=shape["stroke"] or "none", linewidth=shape["width"],
                        linestyle="--" if shape.get("dashed") else "-", zorder=next(order)))
                elif kind == "text":
                    self.axes.text(*shape["at"], "\n".join(shape["lines"]), ha="center",
                                   va="center", fontsize=shape["size"], color=shape["colour"],
                                   family="monospace", zorder=next(order))
        flush()

    def png(self) -> bytes:
        """The picture as PNG bytes."""
        buffer = io.BytesIO()
        self.figure.canvas.print_png(buffer)
        return buffer.getvalue()


def _ball_pixels(points: np.ndarray, width: int, height: int) -> np.ndarray:
    """Viewer coordinates (unit ball, y up) to pixels, the ball filling the shorter side."""
    m = min(width, height)
    return np.column_stack([width / 2 + points[:, 0] * m / 2, height / 2 - points[:, 1] * m / 2])


def turned_model_shapes(rotation, width: int, height: int, model: Model | None = None,
                        ball: bool = True) -> list[dict]:
    """The shapes of ``model`` turned by ``rotation`` (``rotation @ v``), seen down -z.

    Orthographic, the unit ball filling the shorter side of a ``width`` x ``height`` picture.

    Parameters
    ----------
    rotation : (3, 3) array_like
        Applied as given, so a wrong matrix shows as a wrong (even squashed) picture.
    width, height : int
        The picture's size in pixels.
    model : Model, optional
        Defaults to :func:`arcball_model`.
    ball : bool
        Draw the arcball's circle (radius min(width, height) / 2, centred).

    Returns
    -------
    list of dict
        Shapes in drawing order (see :class:`Canvas`).
    """
    model = model or arcball_model()
    rotation = np.asarray(rotation, dtype=float)
    w, h = int(width), int(height)
    shapes = [{"kind": "circle", "centre": [w / 2, h / 2], "radius": min(w, h) / 2 - 1,
               "fill": "#f7f7f7", "stroke": "#888888" if ball else None, "width": 1.5,
               "dashed": True}]
    items = []                                     # (depth, shape)
    for face, colour in zip(model.faces, model.face_colours):
        turned = face @ rotation.T
        normal = np.cross(turned[1] - turned[0], turned[2] - turned[0])
        norm = np.linalg.norm(normal)
        if norm == 0 or normal[2] <= 0:          # seen edge-on or from behind
            continue
        items.append((turned[:, 2].mean(), _polygon(_ball_pixels(turned, w, h),
                                                     _shade(colour, normal / norm), "#333333",
                                                     0.8)))
    for segment, colour in zip(model.segments, model.segment_colours):
        turned = segment @ rotation.T
        items.append((turned[1, 2], _line(_ball_pixels(turned, w, h), colour, 3.0)))
    items.sort(key=lambda item: item[0])
    return shapes + [shape for _, shape in items]


def draw_turned_model(canvas: Canvas, rotation, model: Model | None = None,
                      ball: bool = True) -> None:
    """Draw :func:`turned_model_shapes` on ``canvas`` (its size is the picture's)."""
    canvas.draw(turned_model_shapes(rotation, canvas.width, canvas.height, model, ball))


def _clip_near(points: np.ndarray, near: float) -> np.ndarray:
    """Clip a closed polygon (k, 3) in camera coordinates to z <= -near (Sutherland–Hodgman)."""
    out = []
    for i in range(len(points)):
        s, p = points[i - 1], points[i]
        s_in, p_in = s[2] <= -near, p[2] <= -near
        if s_in != p_in:
            t = (-near - s[2]) / (p[2] - s[2])
            out.append(s + t * (p - s))
        if p_in:
            out.append(p)
    return np.array(out).reshape(-1, 3)


def _perspective_pixels(points: np.ndarray, width: int, height: int, focal: float) -> np.ndarray:
    m = min(width, height)
    depth = -points[:, 2]
    return np.column_stack([width / 2 + focal * points[:, 0] / depth * m / 2,
                            height / 2 - focal * points[:, 1] / depth * m / 2])


def camera_view_shapes(view, width: int, height: int, model: Model | None = None,
                       fov_degrees: float = 50.0, near: float = 0.05) -> list[dict]:
    """The shapes of ``model`` seen through a (4, 4) world-to-camera matrix, looking down -z.

    Parameters
    ----------
    view : (4, 4) array_like
        The view matrix as ``look_at`` builds it; used as given (a transposed or otherwise wrong
        matrix shows as a wrong picture).
    width, height : int
        The picture's size in pixels.
    model : Model, optional
        Defaults to :func:`house_scene`.
    fov_degrees : float
        Field of view across the shorter side of the picture.
    near : float
        Geometry nearer than this (or behind the camera) is cut away.

    Returns
    -------
    list of dict
        Shapes in drawing order (see :class:`Canvas`).
    """
    model = model or house_scene()
    view = np.asarray(view, dtype=float)
    w, h = int(width), int(height)
    focal = 1.0 / np.tan(np.radians(fov_degrees) / 2)
    shapes = [_polygon(np.array([(0, 0), (w, 0), (w, h), (0, h)], dtype=float), "#eef3f8",
                       None, 0.0)]

    def to_camera(points):
        return points @ view[:3, :3].T + view[:3, 3]

    for segment in model.grid:
        clipped = _clip_near(to_camera(segment), near)
        if len(clipped) >= 2:
            shapes.append(_line(_perspective_pixels(clipped[:2], w, h, focal), "#9aa5b1", 0.8))
    items = []                                     # (depth, shape)
    decals = {index: (polygon, colour) for index, polygon, colour in model.decals}
    for index, (face, colour) in enumerate(zip(model.faces, model.face_colours)):
        camera = to_camera(face)
        normal = np.cross(camera[1] - camera[0], camera[2] - camera[0])
        norm = np.linalg.norm(normal)
        if norm == 0 or normal @ camera[0] >= 0:  # facing away from the eye (at the origin)
            continue
        clipped = _clip_near(camera, near)
        if len(clipped) < 3:
            continue
        depth = camera[:, 2].mean()
        items.append((depth, _polygon(_perspective_pixels(clipped, w, h, focal),
                                      _shade(colour, normal / norm), "#333333", 0.8)))
        if index in decals:
            polygon, decal_colour = decals[index]
            clipped = _clip_near(to_camera(polygon), near)
            if len(clipped) >= 3:                 # just in front of its face in the sort
                items.append((depth + 1e-9, _polygon(_perspective_pixels(clipped, w, h, focal),
                                                     _shade(decal_colour, normal / norm),
                                                     "#333333", 0.5)))
    for segment, colour in zip(model.segments, model.segment_colours):
        clipped = _clip_near(to_camera(segment), near)
        if len(clipped) >= 2:
            items.append((clipped[:, 2].max(),
                          _line(_perspective_pixels(clipped[:2], w, h, focal), colour, 2.5)))
    items.sort(key=lambda item: item[0])
    return shapes + [shape for _, shape in items]


def draw_camera_view(canvas: Canvas, view, model: Model | None = None,
                     fov_degrees: float = 50.0, near: float = 0.05) -> None:
    """Draw :func:`camera_view_shapes` on ``canvas`` (its size is the picture's)."""
    canvas.draw(camera_view_shapes(view, canvas.width, canvas.height, model, fov_degrees, near))


def message_shapes(message: str, width: int, height: int) -> list[dict]:
    """A picture that is only a message (what a student's function raised), wrapped to fit."""
    import textwrap

    return [{"kind": "text", "at": [width / 2, height / 2],
             "lines": textwrap.wrap(message, width=max(20, int(width) // 8)) or [""],
             "colour": "#a00000", "size": 9}]


def draw_message(canvas: Canvas, message: str) -> None:
    """Replace the picture by a message (what a student's function raised)."""
    canvas.draw(message_shapes(message, canvas.width, canvas.height))


@functools.lru_cache(maxsize=None)
def _shown_figure_class():
    from matplotlib.figure import Figure

    class ShownFigure(Figure):
        """A figure that shows itself as PNG in any notebook front end."""

        def _repr_png_(self):
            return figure_png(self)

    return ShownFigure


def _shown_figure(**options):
    """A matplotlib figure on the Agg canvas that shows itself as PNG in any notebook front end.

    Built without pyplot, so nothing global changes; ``_repr_png_`` makes it display even where
    matplotlib's inline backend is not active (nbclient with ``MPLBACKEND=Agg``).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    figure = _shown_figure_class()(**options)
    FigureCanvasAgg(figure)
    return figure


def strip_figure(frames: list[bytes], titles: list[str] | None = None, columns: int = 6,
                 title: str | None = None):
    """Lay PNG frames out side by side in one matplotlib figure.

    Parameters
    ----------
    frames : list of bytes
        PNG images, all the same size.
    titles : list of str, optional
        One caption per frame.
    columns : int
        Frames per row.
    title : str, optional
        The figure's title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.image import imread

    count = max(1, len(frames))
    columns = min(columns, count)
    rows = -(-count // columns)
    figure = _shown_figure(figsize=(2.2 * columns, 2.4 * rows + (0.3 if title else 0)), dpi=100)
    for index in range(rows * columns):
        axes = figure.add_subplot(rows, columns, index + 1)
        axes.set_axis_off()
        if index < len(frames):
            axes.imshow(imread(io.BytesIO(frames[index]), format="png"))
            if titles:
                axes.set_title(titles[index], fontsize=8)
    if title:
        figure.suptitle(title, fontsize=10)
    figure.tight_layout()
    return figure


def figure_png(figure) -> bytes:
    """A matplotlib figure as PNG bytes."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    return buffer.getvalue()


def _turn(axis, angle) -> np.ndarray:
    """The matrix of a turn by ``angle`` about the unit ``axis`` (Rodrigues, in matrix form)."""
    n = np.asarray(axis, dtype=float)
    cross = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * (cross @ cross)


def gimbal_axes(angles, order: str = "xyz") -> list[np.ndarray]:
    """The three gimbal axes (world directions) for extrinsic Euler angles.

    With ``R = R_{order[2]} R_{order[1]} R_{order[0]}``, the outer ring turns about the fixed
    axis ``order[2]``, the middle ring about ``order[1]`` carried by the outer ring, and the inner
    ring about ``order[0]`` carried by both.

    Returns
    -------
    list of (3,) arrays
        ``[inner, middle, outer]`` axes, in the order of ``order``.
    """
    basis = {letter: row for letter, row in zip("xyz", np.eye(3))}
    outer = basis[order[2]]
    carry_outer = _turn(outer, angles[2])
    middle = carry_outer @ basis[order[1]]
    carry_middle = _turn(middle, angles[1]) @ carry_outer
    inner = carry_middle @ basis[order[0]]
    return [inner, middle, outer]


def gimbal_picture(angles, order: str = "xyz", size: float = 3.6, title: str | None = None):
    """A three-ring gimbal drawn for the given Euler angles.

    Each ring is the circle perpendicular to its gimbal axis (as in a modelling program's gimbal
    gizmo), coloured by its axis letter. At gimbal lock (middle angle ±π/2) the inner and the
    outer axes coincide and their two rings lie on top of each other.

    Parameters
    ----------
    angles : (3,) array_like
        Radians; ``angles[i]`` is the turn about ``order[i]``, applied in that order about the
        fixed world axes.
    order : str
        One of the six Tait–Bryan orders.
    size : float
        The figure's width and height in inches.
    title : str, optional
        Defaults to the angles and whether they are locked.

    Returns
    -------
    matplotlib.figure.Figure or None
        Shows itself as PNG when it is a cell's last value; None while grading, when nothing
        is drawn.
    """
    from ._env import grading

    if grading():
        return None
    angles = np.asarray(angles, dtype=float)
    axes_3d = gimbal_axes(angles, order)
    # A fixed oblique camera: world -> picture (x right, y up), depth along the third row.
    camera = _turn([1, 0, 0], 0.45) @ _turn([0, 1, 0], -0.6)
    figure = _shown_figure(figsize=(size, size), dpi=100)
    ax = figure.add_axes((0.02, 0.02, 0.96, 0.86))
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_xlim(-1.25, 1.25)
    ax.set_ylim(-1.25, 1.25)
    t = np.linspace(0, 2 * np.pi, 121)
    labels = ("inner", "middle", "outer")
    for axis, letter, radius, label in zip(axes_3d, order, (0.78, 0.9, 1.02), labels):
        helper = np.eye(3)[np.argmin(np.abs(axis))]
        u = np.cross(axis, helper)
        u /= np.linalg.norm(u)
        v = np.cross(axis, u)
        ring = radius * (np.outer(np.cos(t), u) + np.outer(np.sin(t), v)) @ camera.T
        colour = AXIS_COLOURS[letter]
        ax.plot(ring[:, 0], ring[:, 1], color=colour, linewidth=4.5 if label == "outer" else 3.0,
                alpha=0.9, label=f"{label} ring ({letter})")
        tip = 1.2 * axis @ camera.T
        ax.annotate("", xy=tip[:2], xytext=(0, 0),
                    arrowprops=dict(arrowstyle="->", color=colour, linewidth=1.5))
    middle = angles[1]
    locked = abs(np.cos(middle)) < 1e-6
    if title is None:
        title = f"{order}: ({', '.join(f'{a:.2f}' for a in angles)}) rad"
        if locked:
            title += f"\ngimbal lock: the {order[0]} and {order[2]} rings line up"
    figure.suptitle(title, fontsize=9)
    ax.legend(loc="lower left", fontsize=7, frameon=False)
    return figure
