"""The assignments' live widgets under a real mouse: the arcball and the Euler camera viewer.

The notebooks' functions are the reference ones, written into the solution cells of the
student's copy before it is opened (the typing itself is what ``test_student_check`` is about).
Each drag goes through ``page.mouse`` (down, several moves, up) over the widget's picture, and
its pixels are the ones the widget's script computes: relative to the picture's box, scaled from
the displayed size to the widget's logical size. The picture is a ``<canvas>`` the widget's script
draws from the shapes Python sends; one test times a drag at a person's pace and reports the
frames drawn per second.
"""

from __future__ import annotations

import re
import time

import numpy as np
import pytest

from solutions import arcball, euler

from .frame_rate import ARCBALL_FUNCTIONS, fill_solutions, open_arcball, timed_drag
from .harness import kit_console_errors, screenshot, wait_for_kernel_idle
from .notebook_ui import Notebook, picture_png, png_pixels, widget_state

#: The pixel coordinates of a drag are exact (integers on the page, the box as the page has it);
#: what is left is the arithmetic of a few float operations.
STATE_TOLERANCE = 1e-6


class Drag:
    """A drag over a widget's picture, from and to fractions of its box, in whole page pixels."""

    def __init__(self, image, start, end, moves: int = 6):
        self.image = image
        self.box = image.bounding_box()
        self.logical = (int(image.get_attribute("data-width")),
                        int(image.get_attribute("data-height")))
        self.start_page = self._page_point(start)
        self.end_page = self._page_point(end)
        self.moves = moves

    def _page_point(self, fraction):
        return (round(self.box["x"] + fraction[0] * self.box["width"]),
                round(self.box["y"] + fraction[1] * self.box["height"]))

    def pixel(self, page_point):
        """The widget's pixel under a page point, as ``drag_widget.js`` computes it."""
        width, height = self.logical
        return ((page_point[0] - self.box["x"]) * width / self.box["width"],
                (page_point[1] - self.box["y"]) * height / self.box["height"])

    @property
    def start(self):
        return self.pixel(self.start_page)

    @property
    def end(self):
        return self.pixel(self.end_page)

    def perform(self, page) -> None:
        page.mouse.move(*self.start_page)
        page.mouse.down()
        page.mouse.move(*self.end_page, steps=self.moves)
        page.mouse.up()


def wait_for_state(widget, key, expected, timeout_s: float = 20.0):
    """Wait until the widget reports ``key`` close to ``expected``; return what it reports last."""
    deadline = time.monotonic() + timeout_s
    reported = None
    while time.monotonic() < deadline:
        reported = np.asarray(widget_state(widget).get(key), dtype=float)
        if reported.shape == np.shape(expected) and np.allclose(reported, expected,
                                                                atol=STATE_TOLERANCE, rtol=0):
            return reported
        time.sleep(0.1)
    return reported


def changed_fraction(png_before: bytes, png_after: bytes) -> float:
    """The fraction of pixels that differ between two pictures of the same size."""
    before, after = png_pixels(png_before), png_pixels(png_after)
    assert before.shape == after.shape
    return float(np.mean(np.any(np.abs(before - after) > 1e-3, axis=-1)))


#: How much larger than its logical size the arcball's picture is shown: as drawn, and enlarged
#: by the page's style (as a zoomed page or a high-resolution screen would), which the widget's
#: script must scale back to the picture's own pixels.
DISPLAY_SCALES = {"as-drawn": 1.0, "displayed-larger": 1.5}


@pytest.mark.parametrize("display", DISPLAY_SCALES)
def test_a_mouse_drag_over_the_arcball_turns_the_model_as_arcball_update_says(
        student_lab, student_dir, display):
    lab, page = student_lab
    scale = DISPLAY_SCALES[display]
    _, widget = open_arcball(page, lab, student_dir)
    image = widget.locator("canvas.rotkit-image")
    if scale != 1.0:
        width, height = (int(image.get_attribute(f"data-{side}")) * scale
                         for side in ("width", "height"))
        page.add_style_tag(content=f".rotkit-image {{ width: {width}px !important; "
                                   f"height: {height}px !important; }}")
        assert image.bounding_box()["width"] == width
    q_down = widget_state(widget)["orientation"]
    png_before = picture_png(image)

    drag = Drag(image, start=(0.35, 0.55), end=(0.7, 0.3))
    drag.perform(page)
    expected = arcball.arcball_update(q_down, drag.start, drag.end, *drag.logical)
    reported = wait_for_state(widget, "orientation", expected)

    np.testing.assert_allclose(reported, expected, atol=STATE_TOLERANCE, rtol=0)
    assert not np.allclose(reported, q_down, atol=0.05), "the drag did not turn the model"
    text = widget.locator("pre.rotkit-state").inner_text()
    assert text == "q = [" + ", ".join(f"{v:.6f}" for v in expected) + "]"
    assert changed_fraction(png_before, picture_png(image)) > 0.01, "the picture did not change"
    assert widget.locator(".rotkit-error").inner_text() == ""
    screenshot(page, f"arcball-drag-{display}")
    assert kit_console_errors(page) == []


#: A floor far below what a drag gives (``python -m autograder bench`` prints the number): it
#: fails only when frames stop keeping up with the mouse at all, not on a busy machine.
FRAMES_PER_SECOND_FLOOR = 10


def test_an_arcball_drag_draws_frames_as_fast_as_the_mouse_moves(student_lab, student_dir,
                                                                 record_property):
    lab, page = student_lab
    _, widget = open_arcball(page, lab, student_dir)
    timed_drag(page, widget, seconds=0.5)          # the first drag warms the kernel's code up
    rate = timed_drag(page, widget, seconds=2.0)
    record_property("arcball_frames_per_second", round(rate.per_second, 1))
    print(f"arcball drag: {rate.frames} frames in {rate.seconds:.2f} s of mouse movement "
          f"({rate.moves} positions): {rate.per_second:.1f} frames per second")
    assert rate.per_second >= FRAMES_PER_SECOND_FLOOR, rate
    # The frames are the student's functions' answers. The timed drag goes round a circle and
    # ends where it started, so its last frame is the orientation it began with; a straight drag
    # after it must turn the model as the student's arcball_update says.
    q_down = widget_state(widget)["orientation"]
    drag = Drag(widget.locator("canvas.rotkit-image"), start=(0.35, 0.55), end=(0.7, 0.3))
    drag.perform(page)
    expected = arcball.arcball_update(q_down, drag.start, drag.end, *drag.logical)
    np.testing.assert_allclose(wait_for_state(widget, "orientation", expected), expected,
                               atol=STATE_TOLERANCE, rtol=0)
    assert widget.locator(".rotkit-error").inner_text() == ""
    assert kit_console_errors(page) == []


#: The four fixes of the Euler notebook's camera rig, which its step 4 finds one by one, as
#: (pattern, replacement, how many times it occurs): written against what each bug is rather
#: than the rig's exact wording, so that its names and spacing may change.
_NUMBER = r"(?:0|1)(?:\.0)?"
RIG_FIXES = [
    # Degrees: the contract's angles are radians already.
    (r"np\.radians\((yaw|pitch)\)", r"\1", 2),
    # A sign in Ry: +sin top-right, -sin bottom-left.
    (rf"\[\[(\w+), {_NUMBER}, -(\w+)\], \[{_NUMBER}, {_NUMBER}, {_NUMBER}\], \[(\w+), {_NUMBER}, (\w+)\]\]",
     r"[[\1, 0.0, \2], [0.0, 1.0, 0.0], [-\3, 0.0, \4]]", 1),
    # The composition order: elevation first, then heading.
    (r"rig_rotation_x\((\w+)\) @ rig_rotation_y\((\w+)\)", r"rig_rotation_y(\2) @ rig_rotation_x(\1)", 1),
    # The transposed view matrix: the camera's axes are its rows, not its columns.
    (r"np\.column_stack\(\[", "np.array([", 1),
]


def _fixed(rig_source: str) -> str:
    for pattern, replacement, count in RIG_FIXES:
        rig_source, made = re.subn(pattern, replacement, rig_source)
        assert made == count, f"the rig has {made} matches of {pattern!r}, not {count}:\n{rig_source}"
    return rig_source


def _show_viewer(notebook: Notebook, viewer_cell: int, display_cell: int):
    """Run the cell that makes the rig's viewer and the cell that shows it; the live widget."""
    notebook.run(viewer_cell)
    notebook.run(display_cell)
    widget = notebook.output(display_cell).locator(".rotkit-widget.rotkit-camera")
    widget.locator("canvas.rotkit-image").wait_for()
    notebook.cell(display_cell).evaluate("el => el.scrollIntoView({block: 'start'})")
    return widget


def _orbit(drag: Drag, eye_down):
    """What the reference ``orbit_eye`` makes of ``drag`` from ``eye_down``."""
    width, height = drag.logical
    radians_per_pixel = np.pi / min(width, height)
    yaw = (drag.end[0] - drag.start[0]) * radians_per_pixel
    pitch = (drag.end[1] - drag.start[1]) * radians_per_pixel
    return euler.orbit_eye(eye_down, (0.0, 0.0, 0.0), yaw, pitch, (0.0, 1.0, 0.0))


def test_the_euler_viewer_moves_the_wrong_way_until_the_rig_is_fixed(student_lab, student_dir):
    lab, page = student_lab
    notebook = Notebook.open(page, lab, "euler/euler.ipynb")
    notebook.run_all(notebook.setup_indices())
    rig_cell = notebook.index(startswith="# A first attempt at an orbiting camera.")
    viewer_cell = notebook.index(startswith="DRAG_RIGHT = ")
    notebook.run(rig_cell)
    notebook.run(viewer_cell)
    # The cell shows the live viewer (a canvas); the next cell the replayed strip (a picture).
    notebook.output(viewer_cell).locator("canvas.rotkit-image").first.wait_for()
    display_cell = notebook.type_new_cell_below(viewer_cell, "buggy_viewer")
    widget = _show_viewer(notebook, viewer_cell, display_cell)
    image = widget.locator("canvas.rotkit-image")

    eye_down = widget_state(widget)["eye"]
    png_before = picture_png(image)
    drag = Drag(image, start=(0.3, 0.5), end=(0.6, 0.45))
    drag.perform(page)
    wrong = _orbit(drag, eye_down)
    deadline = time.monotonic() + 20
    while widget_state(widget)["eye"] == eye_down and time.monotonic() < deadline:
        time.sleep(0.1)
    buggy_eye = np.asarray(widget_state(widget)["eye"])
    assert not np.allclose(buggy_eye, eye_down), "the drag did not move the buggy view at all"
    assert changed_fraction(png_before, picture_png(image)) > 0.0, "the buggy view's picture is the same"
    assert np.linalg.norm(buggy_eye - wrong) > 0.5, (
        f"the buggy rig already moves the right way: eye {buggy_eye}, orbit_eye says {wrong}")
    screenshot(page, "euler-viewer-buggy")

    notebook.replace_source(rig_cell, _fixed(notebook.cells[rig_cell].source))
    notebook.run(rig_cell)
    widget = _show_viewer(notebook, viewer_cell, display_cell)
    image = widget.locator("canvas.rotkit-image")
    eye_down = widget_state(widget)["eye"]
    png_before = picture_png(image)
    drag = Drag(image, start=(0.3, 0.5), end=(0.6, 0.45))
    drag.perform(page)
    expected = _orbit(drag, eye_down)
    reported = wait_for_state(widget, "eye", expected)

    np.testing.assert_allclose(reported, expected, atol=STATE_TOLERANCE, rtol=0)
    assert np.linalg.norm(expected - np.asarray(eye_down)) > 1.0, "the drag hardly moved the eye"
    assert changed_fraction(png_before, picture_png(image)) > 0.01, "the view's picture did not change"
    assert widget.locator(".rotkit-error").inner_text() == ""
    screenshot(page, "euler-viewer-fixed")
    assert kit_console_errors(page) == []


def _press_a_slider_and_see_the_figure_redrawn(page, notebook, sliders_cell):
    """Arrow keys on the first slider of ``sliders_cell``'s output: its readout moves up and the
    figure below is drawn again; then no error and no console message of the kit."""
    output = notebook.output(sliders_cell)
    handle = output.locator(".widget-slider .noUi-handle").first
    handle.wait_for()
    readout = output.locator(".widget-readout").first
    picture = output.locator("img").first
    picture.wait_for()
    before_value, before_png = readout.inner_text(), picture.get_attribute("src")
    handle.focus()
    for _ in range(6):
        page.keyboard.press("ArrowRight")
    page.wait_for_function("([el, old]) => el.textContent.trim() !== old",
                           arg=[readout.element_handle(), before_value.strip()], timeout=20000)
    # The redraw replaces the picture: look for the output's picture anew each time.
    page.wait_for_function(
        "([area, old]) => { const img = area.querySelector('img');"
        " return img !== null && img.getAttribute('src') !== old; }",
        arg=[output.first.element_handle(), before_png], timeout=30000)
    assert float(readout.inner_text()) > float(before_value)
    wait_for_kernel_idle(page)                  # each key press redraws; the last one too
    assert notebook.errors_in(sliders_cell) == ""
    assert kit_console_errors(page) == []


def _run_up_to_the_sliders(student_lab, student_dir, assignment, reference, functions,
                           imports, sliders):
    """Open ``assignment``'s notebook with ``functions`` answered from ``reference``; run its
    set-up, those answers, the cell starting with ``imports`` and the one starting with
    ``sliders``; returns the page, the notebook and the sliders cell's index."""
    lab, page = student_lab
    fill_solutions(student_dir / assignment / f"{assignment}.ipynb", reference, functions)
    notebook = Notebook.open(page, lab, f"{assignment}/{assignment}.ipynb")
    notebook.run_all(notebook.setup_indices())
    notebook.run_all(notebook.index(grade_id=name) for name in functions)
    notebook.run(notebook.index(startswith=imports))
    sliders_cell = notebook.index(startswith=sliders)
    notebook.run(sliders_cell)
    return page, notebook, sliders_cell


def test_the_lerp_against_slerp_sliders_redraw_the_students_curves_in_jupyterlab(
        student_lab, student_dir):
    """The slerp notebook's sliders are live ipywidgets: moving one redraws the figure."""
    from solutions import slerp as reference

    page, notebook, sliders_cell = _run_up_to_the_sliders(
        student_lab, student_dir, "slerp", reference, ("nlerp", "quat_pow", "slerp"),
        "from autograder.student.lerp_speed import", "sliders = lerp_slerp_sliders(")
    _press_a_slider_and_see_the_figure_redrawn(page, notebook, sliders_cell)
    screenshot(page, "slerp-sliders")


def test_the_double_cover_sliders_turn_the_students_q_and_minus_q_in_jupyterlab(
        student_lab, student_dir):
    """The arcball notebook's double-cover sliders are live: a new angle redraws q and −q,
    each turned by the student's own quat_from_axis_angle and quat_to_matrix."""
    from solutions import arcball as reference

    page, notebook, sliders_cell = _run_up_to_the_sliders(
        student_lab, student_dir, "arcball", reference, ("quat_from_axis_angle", "quat_to_matrix"),
        "from autograder.student.double_cover import", "sliders = double_cover_sliders(")
    _press_a_slider_and_see_the_figure_redrawn(page, notebook, sliders_cell)
    screenshot(page, "arcball-double-cover-sliders")
