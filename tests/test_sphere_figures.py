"""The double-cover and lerp-against-slerp figures: drawn once in the student package for the
lectures and the notebooks, from the student's functions when a notebook passes them, with
sliders in a kernel and a static picture without widgets."""

import builtins
import sys
from pathlib import Path

import matplotlib
import nbformat
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from autograder.authoring.notebook_sync import notebook_path  # noqa: E402
from autograder.student import double_cover, gimbal_picture, lerp_speed, sliders  # noqa: E402
from solutions.arcball import quat_from_axis_angle, quat_to_matrix  # noqa: E402
from solutions.slerp import nlerp, slerp  # noqa: E402

LECTURES = Path(__file__).resolve().parents[1] / "lectures"
PNG = b"\x89PNG"


def _half_angle_from_sine(q):
    """A wrong quat_to_matrix: the angle read as 2 asin|v| forgets the sign of w."""
    q = np.asarray(q, dtype=float)
    v = q[:3]
    angle = 2 * np.arcsin(min(1.0, np.linalg.norm(v)))
    return Rotation.from_rotvec(angle * v / np.linalg.norm(v)).as_matrix()


def _panels():
    fig = plt.figure()
    return fig, [fig.add_subplot(1, 3, 1), fig.add_subplot(1, 3, 2, projection="3d"),
                 fig.add_subplot(1, 3, 3, projection="3d")]


@pytest.fixture
def no_ipywidgets(monkeypatch):
    real_import = builtins.__import__

    def refuse(name, *args, **kwargs):
        if name == "ipywidgets":
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", refuse)


# --- the double cover ------------------------------------------------------------------------


@pytest.mark.parametrize("functions", [(None, None), (quat_from_axis_angle, quat_to_matrix)],
                         ids=["plain-maths", "a-students-functions"])
@pytest.mark.parametrize("theta", [0.0, 2.1, 5.2, 4 * np.pi])
def test_q_and_minus_q_turn_the_frame_alike(functions, theta):
    fig, panels = _panels()
    assert double_cover.double_cover_row(*panels, theta, [0.3, 0.5, 0.8], *functions) is True
    assert panels[2].get_title() == "R(q) = R(−q)"
    plt.close(fig)


def test_a_quat_to_matrix_that_tells_q_from_minus_q_shows_two_frames():
    fig, panels = _panels()
    same = double_cover.double_cover_row(*panels, np.radians(300.0), [0.3, 0.5, 0.8],
                                         quat_from_axis_angle, _half_angle_from_sine)
    assert same is False and "≠" in panels[2].get_title()
    plt.close(fig)


def test_the_circle_shows_the_students_quaternion():
    calls = []

    def recording(axis, angle):
        calls.append(angle)
        return quat_from_axis_angle(axis, angle)

    fig, panels = _panels()
    double_cover.double_cover_row(*panels, 2.0, [0, 0, 1], recording, quat_to_matrix)
    assert calls == [2.0]
    # The blue dot is q: w = cos(1), the vector part along z = sin(1).
    dots = [line.get_xydata()[0] for line in panels[0].lines if line.get_marker() == "o"]
    assert np.allclose(dots, [[np.cos(1.0), np.sin(1.0)], [-np.cos(1.0), -np.sin(1.0)]])
    plt.close(fig)


def test_the_static_picture_is_a_png_with_a_row_per_turn():
    figure = double_cover.double_cover_picture(quat_from_axis_angle, quat_to_matrix)
    assert len(figure.axes) == 6
    assert figure._repr_png_().startswith(PNG)


def test_the_double_cover_sliders_redraw_with_the_students_functions():
    pytest.importorskip("ipywidgets")
    seen = []

    def recording(q):
        seen.append(np.asarray(q, dtype=float))
        return quat_to_matrix(q)

    widget = double_cover.double_cover_sliders(quat_from_axis_angle, recording)
    assert [c.description for c in widget.children[:3]] == ["θ (°)", "axis azimuth (°)",
                                                           "axis elevation (°)"]
    assert len(seen) == 2 and np.allclose(seen[0], -seen[1])  # q and −q, at the start values
    widget.children[0].value = 300.0
    assert len(seen) == 4 and seen[2][3] < 0  # redrawn at 300°: w = cos(150°)


def test_without_ipywidgets_the_double_cover_degrades_to_the_static_picture(no_ipywidgets, capsys):
    assert double_cover.double_cover_sliders(quat_from_axis_angle, quat_to_matrix) is None
    assert "static picture" in capsys.readouterr().out
    assert double_cover.double_cover_picture(quat_from_axis_angle, quat_to_matrix) is not None


# --- lerp against slerp ----------------------------------------------------------------------


@pytest.mark.parametrize("turn", [60.0, 150.0, 300.0])
def test_the_measured_speeds_of_nlerp_and_slerp_match_the_formulas(turn):
    fig, axes = plt.subplots(1, 2)
    peak = lerp_speed.lerp_slerp_axes(*axes, turn, nlerp, slerp)
    omega = np.radians(min(turn, 360.0 - turn)) / 2  # the short way round
    assert peak == pytest.approx(2 * np.tan(omega / 2) / omega, rel=1e-4)
    slerp_speed = axes[1].lines[1].get_ydata()
    assert np.allclose(slerp_speed, np.degrees(2 * omega), rtol=1e-6)  # constant
    plt.close(fig)


def test_the_plot_measures_the_functions_it_is_given():
    # A "slerp" that is nlerp speeds up in the middle just as nlerp does: the ratio is one.
    fig, axes = plt.subplots(1, 2)
    assert lerp_speed.lerp_slerp_axes(*axes, 150.0, nlerp, nlerp) == pytest.approx(1.0)
    plt.close(fig)


def test_without_functions_the_closed_forms_take_the_long_way():
    fig, axes = plt.subplots(1, 2)
    peak = lerp_speed.lerp_slerp_axes(*axes, 300.0)
    assert peak == pytest.approx(2 * np.tan(np.radians(75.0)) / np.radians(150.0))
    assert "the long way" in axes[0].get_title()
    plt.close(fig)


def test_the_lerp_slerp_static_picture_is_a_png():
    figure = lerp_speed.lerp_slerp_picture(nlerp, slerp)
    assert len(figure.axes) == 4
    assert figure._repr_png_().startswith(PNG)


def test_the_lerp_slerp_slider_redraws_with_the_students_slerp():
    pytest.importorskip("ipywidgets")
    times = []

    def recording(q0, q1, t):
        times.append(t)
        return slerp(q0, q1, t)

    widget = lerp_speed.lerp_slerp_sliders(nlerp, recording)
    assert widget.children[0].description == "turn (°)" and len(times) == 201
    widget.children[0].value = 200.0
    assert len(times) == 402


def test_without_ipywidgets_the_lerp_slerp_plot_degrades_to_the_static_picture(no_ipywidgets,
                                                                              capsys):
    assert lerp_speed.lerp_slerp_sliders(nlerp, slerp) is None
    assert "static picture" in capsys.readouterr().out


# --- while grading, and where the code lives --------------------------------------------------


def test_nothing_is_drawn_while_grading(monkeypatch):
    monkeypatch.setenv("ROTKIT_GRADING", "1")

    def never(*args):
        raise AssertionError("called while grading")

    assert double_cover.double_cover_picture(never, never) is None
    assert double_cover.double_cover_sliders(never, never) is None
    assert lerp_speed.lerp_slerp_picture(never, never) is None
    assert lerp_speed.lerp_slerp_sliders(never, never) is None
    assert gimbal_picture((0.3, 0.4, 0.2), "xyz") is None


@pytest.mark.parametrize("execution", ["autograde", "validate"])
def test_nbgrader_runs_get_the_static_pictures_without_sliders(monkeypatch, capsys, execution):
    # nbgrader sets NBGRADER_EXECUTION while it runs a notebook; no one can drag there.
    pytest.importorskip("ipywidgets")
    monkeypatch.setenv("NBGRADER_EXECUTION", execution)
    assert double_cover.double_cover_sliders(quat_from_axis_angle, quat_to_matrix) is None
    assert lerp_speed.lerp_slerp_sliders(nlerp, slerp) is None
    assert sliders.interactive(lambda turn: None, turn=("turn", 0.0, 1.0, 0.5, 0.5)) is None
    assert capsys.readouterr().out == ""
    assert double_cover.double_cover_picture(quat_from_axis_angle, quat_to_matrix) is not None
    assert lerp_speed.lerp_slerp_picture(nlerp, slerp) is not None


def test_the_lectures_draw_with_the_same_code():
    sys.path.insert(0, str(LECTURES))
    try:
        import _figures
    finally:
        sys.path.remove(str(LECTURES))
    assert _figures.double_cover_row is double_cover.double_cover_row
    assert _figures.lerp_slerp_axes is lerp_speed.lerp_slerp_axes
    assert _figures.interactive is sliders.interactive


@pytest.mark.parametrize("assignment, calls", [
    ("arcball", ["double_cover_picture(quat_from_axis_angle, quat_to_matrix)",
                 "double_cover_sliders(quat_from_axis_angle, quat_to_matrix)"]),
    ("slerp", ["lerp_slerp_picture(nlerp, slerp)", "lerp_slerp_sliders(nlerp, slerp)"]),
])
def test_the_notebooks_show_the_figures_with_the_students_functions(assignment, calls):
    code = [c.source for c in nbformat.read(notebook_path(assignment), as_version=4).cells
            if c.cell_type == "code"]
    at = [next(i for i, source in enumerate(code) if call in source) for call in calls]
    assert at[0] < at[1]  # the static picture first, then the sliders
    assert not any("_figures" in source for source in code)  # the lectures' module is not shipped
