"""Do the feedback pictures draw every function's cases, whatever a submission returned?"""

from __future__ import annotations

import math
import re
import struct
import zlib

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from autograder import ASSIGNMENTS, specs
from autograder.student.plots import PICTURES, draw, figure_for, pictured, png_bytes, save_figures
from autograder.student.report import AssignmentResult, CaseResult, FunctionResult

#: Function -> its picture kind, as its spec declares it.
PICTURE = {f.name: f.picture for a in ASSIGNMENTS for f in specs.load(a).functions}


def _result(function, points, score, cases=(), **fields):
    """A FunctionResult with the function's own picture kind, as the judge gives it."""
    return FunctionResult(function, points, score, list(cases), picture=PICTURE.get(function),
                          **fields)

WINDOW = (0.0, 0.0, 2.0, 2.0)


def _quat(axis, angle):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.append(np.sin(angle / 2) * axis, np.cos(angle / 2))


def _matrix(q):
    return Rotation.from_quat(q).as_matrix()


def _view_matrix(eye, target, up):
    eye, target, up = (np.asarray(a, float) for a in (eye, target, up))
    forward = (target - eye) / np.linalg.norm(target - eye)
    side = np.cross(forward, up)
    side /= np.linalg.norm(side)
    upward = np.cross(side, forward)
    view = np.eye(4)
    view[:3, :3] = np.array([side, upward, -forward])
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def _gram_schmidt(matrix):
    a, b, _ = np.asarray(matrix, float).T
    x = a / np.linalg.norm(a)
    y = b - (b @ x) * x
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def _ball(x, y, width, height):
    m = min(width, height)
    sx, sy = (2 * x - width) / m, (height - 2 * y) / m
    inside = 1 - sx * sx - sy * sy
    if inside >= 0:
        return np.array([sx, sy, math.sqrt(inside)])
    return np.array([sx, sy, 0.0]) / math.hypot(sx, sy)


def _drag(p0, p1):
    return np.append(np.cross(p0, p1), p0 @ p1)


def _hamilton(q1, q2):
    return (Rotation.from_quat(q1) * Rotation.from_quat(q2)).as_quat(canonical=False)


def _slerp(q0, q1, t):
    t = np.atleast_1d(t)
    omega = math.acos(np.clip(q0 @ q1, -1, 1))
    return np.array([(math.sin((1 - s) * omega) * q0 + math.sin(s * omega) * q1) / math.sin(omega)
                     for s in t])


Q_A = _quat((1, 2, 0.5), 0.9)
Q_B = _quat((0, 1, 1), -1.3)
EULER = np.array([0.3, -0.5, 1.1])
BALL_P0 = _ball(300, 260, 640, 480)
BALL_P1 = _ball(420, 180, 640, 480)
NOISY = Rotation.from_rotvec([0.2, 0.4, -0.3]).as_matrix() + 0.05 * np.arange(9).reshape(3, 3) / 9
ARC_DOWN = _quat((0, 1, 0), 0.4)

#: function -> (inputs, expected, a wrong answer the way a student might give it)
EXAMPLES = {
    "outcode": ({"point": (-1.0, 3.0), "window": WINDOW}, 9, 6),
    "clip_line": ({"p0": (-1.0, 1.0), "p1": (3.0, 1.5), "window": WINDOW},
                  (np.array([0.0, 1.125]), np.array([2.0, 1.375])),
                  (np.array([2.0, 1.375]), np.array([0.0, 1.125]))),
    "clip_polygon": ({"vertices": [(1, 1), (3, 1), (3, 3), (1, 3)], "window": WINDOW},
                     [np.array(v, float) for v in [(1, 1), (2, 1), (2, 2), (1, 2)]],
                     [np.array(v, float) for v in [(1, 2), (2, 2), (2, 1), (1, 1)]]),
    "rotation_x": ({"theta": 0.7}, Rotation.from_euler("x", 0.7).as_matrix(),
                   Rotation.from_euler("x", 0.7).as_matrix().T),
    "rotation_y": ({"theta": 0.7}, Rotation.from_euler("y", 0.7).as_matrix(),
                   Rotation.from_euler("y", 0.7 * math.pi / 180).as_matrix()),
    "rotation_z": ({"theta": -2.0}, Rotation.from_euler("z", -2.0).as_matrix(),
                   Rotation.from_euler("z", 2.0).as_matrix()),
    "euler_to_matrix": ({"angles": EULER, "order": "xyz"},
                        Rotation.from_euler("xyz", EULER).as_matrix(),
                        Rotation.from_euler("XYZ", EULER).as_matrix()),
    "matrix_to_euler": ({"R": Rotation.from_euler("yzx", EULER).as_matrix(), "order": "yzx"},
                        EULER, EULER + np.array([0.0, 0.4, -0.2])),
    "is_gimbal_lock": ({"angles": (0.3, math.pi / 2, 0.2), "order": "xyz", "tol": 1e-6},
                       True, False),
    "look_at": ({"eye": (3.0, 2.0, 5.0), "target": (0.0, 0.0, 0.0), "up": (0.0, 1.0, 0.0)},
                _view_matrix((3, 2, 5), (0, 0, 0), (0, 1, 0)),
                _view_matrix((3, 2, 5), (0, 0, 0), (0, 1, 0)).T),
    "orbit_eye": ({"eye": (0.0, 1.0, 5.0), "target": (0.0, 1.0, 0.0), "yaw": 0.5, "pitch": 0.3,
                   "up": (0.0, 1.0, 0.0)},
                  np.array([0.0, 1.0, 0.0]) + Rotation.from_euler("yx", [0.5, -0.3]).apply([0, 0, 5]),
                  np.array([0.0, 1.0, 0.0]) + Rotation.from_euler("y", -0.5).apply([0, 0, 5])),
    "orthonormalize": ({"R": NOISY}, _gram_schmidt(NOISY), NOISY),
    "quat_multiply": ({"q1": Q_A, "q2": Q_B}, _hamilton(Q_A, Q_B), _hamilton(Q_B, Q_A)),
    "quat_conjugate": ({"q": Q_A}, Q_A * [-1, -1, -1, 1], Q_A),
    "quat_from_axis_angle": ({"axis": (0.0, 0.0, 2.0), "angle": 1.0}, _quat((0, 0, 1), 1.0),
                             _quat((0, 0, 1), 2.0)),
    "quat_to_axis_angle": ({"q": _quat((0, 0, 1), 1.0)}, (np.array([0.0, 0.0, 1.0]), 1.0),
                           (np.array([0.0, 0.0, 1.0]), 0.5)),
    "quat_to_matrix": ({"q": Q_A}, _matrix(Q_A), _matrix(Q_A).T),
    "matrix_to_quat": ({"R": _matrix(Q_B)}, Q_B, np.roll(Q_B, 1)),
    "quat_rotate": ({"q": Q_A, "v": (1.0, 2.0, 0.0)}, _matrix(Q_A) @ [1, 2, 0],
                    _matrix(Q_A).T @ [1, 2, 0]),
    "rotate_axis_angle": ({"v": (1.0, 0.0, 0.0), "axis": (0.0, 0.0, 1.0), "angle": 0.8},
                          np.array([math.cos(0.8), math.sin(0.8), 0.0]),
                          np.array([math.cos(45.8), math.sin(45.8), 0.0])),
    "rotation_between": ({"u": (1.0, 0.0, 0.0), "v": (0.0, 2.0, 0.0)},
                         _quat((0, 0, 1), math.pi / 2), _quat((0, 0, 1), math.pi)),
    "arcball_point": ({"x": 400, "y": 100, "width": 640, "height": 480}, _ball(400, 100, 640, 480),
                      _ball(400, 380, 640, 480)),
    "arcball_quat": ({"p0": BALL_P0, "p1": BALL_P1}, _drag(BALL_P0, BALL_P1),
                     _quat(np.cross(BALL_P0, BALL_P1), math.acos(BALL_P0 @ BALL_P1))),
    "arcball_update": ({"q_down": ARC_DOWN, "start": (300, 260), "current": (420, 180),
                        "width": 640, "height": 480},
                       _hamilton(_drag(BALL_P0, BALL_P1), ARC_DOWN),
                       _hamilton(ARC_DOWN, _drag(BALL_P0, BALL_P1))),
    "nlerp": ({"q0": Q_A, "q1": Q_B, "t": 0.3},
              ((0.7 * Q_A + 0.3 * Q_B) / np.linalg.norm(0.7 * Q_A + 0.3 * Q_B)),
              0.7 * Q_A + 0.3 * Q_B),
    "slerp": ({"q0": Q_A, "q1": Q_B, "t": np.linspace(0, 1, 6)},
              _slerp(Q_A, Q_B, np.linspace(0, 1, 6)),
              np.array([(1 - s) * Q_A + s * Q_B for s in np.linspace(0, 1, 6)])
              / np.linalg.norm([(1 - s) * Q_A + s * Q_B for s in np.linspace(0, 1, 6)],
                               axis=1)[:, None]),
}

HOSTILE = "<script>alert('x')</script>"


def _nan_like(value):
    if isinstance(value, tuple):
        return tuple(_nan_like(v) for v in value)
    if isinstance(value, list):
        return [_nan_like(v) for v in value]
    return np.full(np.shape(value), np.nan) if np.ndim(value) else float("nan")


def _huge_like(value):
    if isinstance(value, (tuple, list)):
        return type(value)(_huge_like(v) for v in value)
    if isinstance(value, (bool, np.bool_)):
        return 10**40
    return np.asarray(value, float) * 1e300 + 1e300


#: Kind of answer -> (status, how to build the returned value from the example).
RETURNS = {
    "pass": ("pass", lambda expected, wrong: expected),
    "fail": ("fail", lambda expected, wrong: wrong),
    "none": ("fail", lambda expected, wrong: None),
    "wrong-shape": ("fail", lambda expected, wrong: np.zeros((2, 7))),
    "nan": ("fail", lambda expected, wrong: _nan_like(expected)),
    "string": ("fail", lambda expected, wrong: HOSTILE),
    "huge": ("fail", lambda expected, wrong: _huge_like(expected)),
    "ragged": ("fail", lambda expected, wrong: [[1.0, 2.0], [3.0], "x"]),
    "raised": ("error", lambda expected, wrong: None),
}


def _case(function, label, returned, status, *, visible=True, expected=None, inputs=None,
          raises=None, message=""):
    example_inputs, example_expected, _ = EXAMPLES[function]
    return CaseResult(
        case_id=f"{function}/{label}", function=function, visible=visible,
        inputs=example_inputs if inputs is None else inputs,
        expected=example_expected if expected is None and raises is None else expected,
        returned=returned, status=status,
        message=message or ("" if status == "pass" else "wrong answer"),
        error=None if status == "pass" else 0.5, raises=raises)


def _function_result(function, kind):
    status, make = RETURNS[kind]
    inputs, expected, wrong = EXAMPLES[function]
    cases = [
        _case(function, f"answer-{kind}", make(expected, wrong), status, visible=False),
        _case(function, "context", expected, "pass"),
    ]
    return _result(function, 2.0, 1.0, cases)


def _is_png(data: bytes) -> bool:
    return data[:8] == b"\x89PNG\r\n\x1a\n"


def _distinct_colours(data: bytes) -> int:
    """How many distinct RGB(A) pixels the PNG has, decoded with zlib only."""
    width, height, depth, colour_type = struct.unpack(">IIBB", data[16:26])
    assert depth == 8
    channels = {2: 3, 6: 4}[colour_type]
    stream, position = b"", 8
    while position < len(data):
        length, kind = struct.unpack(">I4s", data[position:position + 8])
        if kind == b"IDAT":
            stream += data[position + 8:position + 8 + length]
        position += 12 + length
    raw = zlib.decompress(stream)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for row in range(height):
        start = row * (stride + 1)
        method, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if method == 1:
                line[i] = (line[i] + left) & 255
            elif method == 2:
                line[i] = (line[i] + up) & 255
            elif method == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif method == 4:
                guess = left + up - corner
                pa, pb, pc = abs(guess - left), abs(guess - up), abs(guess - corner)
                best = left if pa <= pb and pa <= pc else up if pb <= pc else corner
                line[i] = (line[i] + best) & 255
        rows.append(bytes(line))
        previous = line
    pixels = b"".join(rows)
    return len({pixels[i:i + channels] for i in range(0, len(pixels), channels * 7)})


@pytest.mark.parametrize("kind", list(RETURNS))
@pytest.mark.parametrize("function", list(EXAMPLES))
def test_every_function_draws_whatever_came_back(function, kind):
    fig = figure_for(_function_result(function, kind))
    assert _is_png(png_bytes(fig))


@pytest.mark.parametrize("kind", ["none", "string", "wrong-shape", "raised"])
@pytest.mark.parametrize("function", list(EXAMPLES))
def test_an_undrawable_answer_is_described_in_the_picture(function, kind):
    fig = figure_for(_function_result(function, kind))
    words = " ".join(t.get_text() for ax in fig.axes for t in ax.texts).lower()
    assert "returned" in words


@pytest.mark.parametrize("visible_only", [True, False])
@pytest.mark.parametrize("function", ["clip_line", "outcode", "euler_to_matrix"])
def test_the_title_fits_the_picture(function, visible_only):
    # check()'s title once ran off both sides of a two-panel picture.
    fig = figure_for(_function_result(function, "fail"), visible_only=visible_only)
    renderer = fig.canvas.get_renderer()
    title = fig._suptitle.get_window_extent(renderer)
    width = fig.get_figwidth() * fig.dpi
    assert 0 <= title.x0 and title.x1 <= width, (fig._suptitle.get_text(), title, width)


def test_a_function_without_cases_has_no_picture():
    assert figure_for(_result("slerp", 1.0, 0.0)) is None


def test_a_question_without_a_picture_kind_has_no_picture():
    function_result = _function_result("clip_line", "fail")
    function_result.picture = None  # a concept question
    assert figure_for(function_result) is None


def test_the_picture_is_chosen_by_kind_not_by_name():
    function_result = _function_result("quat_conjugate", "fail")
    function_result.function = "my_conjugate"
    assert _is_png(png_bytes(figure_for(function_result)))


def test_every_example_has_a_picture_kind():
    assert all(PICTURE[function] in PICTURES for function in EXAMPLES)


def test_the_case_ids_are_the_panel_titles():
    fig = figure_for(_function_result("clip_line", "fail"))
    titles = [ax.get_title() for ax in fig.axes]
    assert titles[0].startswith("answer-fail") and "hidden" in titles[0]
    assert titles[1].startswith("context") and "passed" in titles[1]


def test_failed_cases_come_before_passed_ones():
    cases = [_case("outcode", f"ok-{i}", 9, "pass") for i in range(4)]
    cases.append(_case("outcode", "wrong", 6, "fail"))
    fig = figure_for(_result("outcode", 1.0, 0.8, cases))
    assert [ax.get_title().split("\n")[0] for ax in fig.axes] == ["wrong", "ok-0"]


def test_bad_input_cases_are_listed_as_text():
    bad = _case("quat_from_axis_angle", "zero-axis", np.array([0.0, 0.0, 0.0, 1.0]), "fail",
                inputs={"axis": (0, 0, 0), "angle": 1.0}, raises="ValueError",
                message="returned a value where ValueError was expected")
    good = _case("quat_from_axis_angle", "quarter-turn", EXAMPLES["quat_from_axis_angle"][1], "pass")
    fig = figure_for(_result("quat_from_axis_angle", 1.0, 0.5, [good, bad]))
    text_panel = fig.axes[-1]
    assert text_panel.get_title().startswith("bad input: 1 of 1 failed")
    assert "should raise ValueError" in " ".join(t.get_text() for t in text_panel.texts)
    assert not text_panel.lines and not text_panel.patches


def test_scalar_interpolation_cases_on_one_pair_join_into_one_path():
    inputs, _, _ = EXAMPLES["nlerp"]
    cases = [
        _case("nlerp", f"t{t}", None, "pass", inputs={**inputs, "t": t},
              expected=_slerp(Q_A, Q_B, t)[0])
        for t in (0.0, 0.5, 1.0)
    ]
    for case in cases:
        case.returned = case.expected
    fig = figure_for(_result("nlerp", 1.0, 1.0, cases))
    angle_panel = fig.axes[1]
    expected_line = next(line for line in angle_panel.lines if len(line.get_xdata()) == 3)
    assert list(expected_line.get_xdata()) == [0.0, 0.5, 1.0]


def test_save_figures_writes_one_png_per_function(tmp_path):
    functions = [_function_result(name, "fail") for name in ("outcode", "clip_line", "clip_polygon")]
    functions.append(_result("nothing", 1.0, 0.0))
    result = AssignmentResult(assignment="clipping", functions=functions)
    paths = save_figures(result, tmp_path / "pictures")
    assert sorted(paths) == ["clip_line", "clip_polygon", "outcode"]
    assert paths["clip_line"] == tmp_path / "pictures" / "clipping-clip_line.png"
    assert sorted(p.name for p in (tmp_path / "pictures").iterdir()) == sorted(
        p.name for p in paths.values())


def test_only_functions_that_lost_credit_and_have_a_picture_are_pictured(tmp_path):
    lost = _function_result("clip_line", "fail")
    full = _function_result("outcode", "pass")
    full.score = full.points
    concept = FunctionResult("TRIVIAL_REJECT_TEST", 1.0, 0.0, [_case("outcode", "c", 1, "fail")])
    result = AssignmentResult("clipping", [lost, full, concept, _result("clip_polygon", 3.0, 0.0)])
    assert pictured(result) == [lost]
    assert sorted(draw(result)) == ["clip_line"]
    assert sorted(save_figures(result, tmp_path)) == ["clip_line"]
    assert [p.name for p in tmp_path.iterdir()] == ["clipping-clip_line.png"]


@pytest.mark.parametrize("function", ["outcode", "clip_line", "clip_polygon"])
def test_saved_pictures_are_valid_and_not_blank(tmp_path, function):
    result = AssignmentResult("clipping", [_function_result(function, "fail")])
    data = save_figures(result, tmp_path)[function].read_bytes()
    assert _is_png(data)
    assert _distinct_colours(data) > 10


def test_save_figures_keeps_file_names_inside_the_folder(tmp_path):
    result = AssignmentResult("../../etc", [_function_result("outcode", "fail")])
    path = save_figures(result, tmp_path)["outcode"]
    assert path.parent == tmp_path and path.name.endswith("-outcode.png")


@pytest.mark.parametrize("inputs", [{}, None, {"window": "wide", "q0": [1, 2]}],
                         ids=["empty", "none", "garbage"])
@pytest.mark.parametrize("function", list(EXAMPLES))
def test_inputs_that_cannot_be_read_are_described_not_raised(function, inputs):
    _, expected, wrong = EXAMPLES[function]
    case = _case(function, "odd-inputs", wrong, "fail", inputs=inputs)
    case.inputs = inputs
    fig = figure_for(_result(function, 1.0, 0.0, [case]))
    assert _is_png(png_bytes(fig))


def _png_pixels(data: bytes) -> np.ndarray:
    import io

    import matplotlib.image

    return matplotlib.image.imread(io.BytesIO(data), format="png")


@pytest.mark.parametrize("function", list(EXAMPLES))
def test_a_picture_on_the_copied_blank_layout_is_the_picture_made_anew(function, monkeypatch):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from autograder.student import plots

    def made_anew(size, boxes):
        fig = Figure(figsize=size, dpi=plots.DPI)
        FigureCanvasAgg(fig)
        fig._blank_panels = {}
        for box in boxes:
            ax = fig.add_axes(box)
            ax.set_aspect("equal", adjustable="box")
            ax.set_axis_off()
            fig._blank_panels[tuple(box)] = ax
        return fig

    result = _function_result(function, "fail")
    copied = png_bytes(figure_for(result))
    png_bytes(figure_for(result))              # a second picture on the same kept renderer
    monkeypatch.setattr(plots, "_blank_figure", made_anew)
    anew = png_bytes(figure_for(result))
    assert np.array_equal(_png_pixels(copied), _png_pixels(anew))


def test_check_without_its_picture_shows_the_same_table():
    from autograder.student import checking
    from autograder.student.visible import find
    from solutions.clipping import clip_line

    result, answers = checking.run_visible(clip_line, "clip_line")
    cases = {case.case_id: case for case in find("clip_line").cases}
    with_picture = checking._html(result, answers, cases)
    without = checking._html(result, answers, cases, with_picture=False)
    assert 'class="rotkit-picture"' in with_picture and "rotkit-picture" not in without
    assert without == re.sub(r'<img class="rotkit-picture"[^>]*>', "", with_picture)


def _agg_pixels(fig, canvas_class) -> bytes:
    from matplotlib import rc_context

    from autograder.student import plots

    canvas_class(fig)
    with rc_context(plots._PNG_RC):
        fig.canvas.draw()
    return bytes(fig.canvas.buffer_rgba())


@pytest.mark.parametrize("function", list(EXAMPLES))
def test_kept_text_bitmaps_draw_what_agg_draws(function):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from autograder.student import plots

    result = _function_result(function, "fail")
    plain = _agg_pixels(figure_for(result), FigureCanvasAgg)
    first = _agg_pixels(figure_for(result), plots._ReusedRendererCanvas)
    again = _agg_pixels(figure_for(result), plots._ReusedRendererCanvas)   # from kept bitmaps
    assert first == plain and again == plain


def test_kept_text_bitmaps_tell_apart_size_weight_angle_and_antialiasing():
    """One text in many fonts, sizes, angles and colours, drawn twice on kept bitmaps: each is
    the pixels Agg draws, so nothing that shapes a bitmap is missing from what keeps it."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from autograder.student import plots

    def figure():
        fig = Figure(figsize=(4, 3), dpi=plots.DPI)
        for row, (size, weight, style) in enumerate([(7, "normal", "normal"), (7, "bold", "normal"),
                                                     (9, "normal", "italic"), (6.5, "normal", "normal")]):
            for column, angle in enumerate((0, 30, 90, 200)):
                fig.text(0.05 + 0.24 * column, 0.1 + 0.22 * row, "g0.5 Wy", fontsize=size,
                         fontweight=weight, fontstyle=style, rotation=angle,
                         color=("#1f6fb4", "#e8711a")[(row + column) % 2],
                         antialiased=(row + column) % 3 != 0)
        return fig

    plain = _agg_pixels(figure(), FigureCanvasAgg)
    assert _agg_pixels(figure(), plots._ReusedRendererCanvas) == plain
    assert _agg_pixels(figure(), plots._ReusedRendererCanvas) == plain


def test_a_long_returned_text_is_drawn_but_not_kept():
    """A submission's text can be as long as the wire allows: drawn like any other, it does not
    stay in the store of kept bitmaps, which stays within its bytes."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from autograder.student import plots

    def figure():
        fig = Figure(figsize=(3, 2), dpi=plots.DPI)
        fig.text(0.0, 0.5, "W" * 20_000, fontsize=40)
        fig.text(0.1, 0.2, "kept", fontsize=7)
        return fig

    plain = _agg_pixels(figure(), FigureCanvasAgg)
    assert _agg_pixels(figure(), plots._ReusedRendererCanvas) == plain
    kept = plots._TextImageRenderer._kept
    assert all(image.nbytes <= plots._TextImageRenderer.MAX_BYTES // 64
               for image, *_ in kept.images.values())
    assert any(key[0] == "kept" for key in kept.images)
    assert not any(key[0].startswith("WWW") for key in kept.images)
    assert kept.bytes == sum(image.nbytes for image, *_ in kept.images.values())
