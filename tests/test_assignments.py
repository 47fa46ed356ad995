"""The four assignment notebooks as a student meets them: in the course order, with objectives,
a lecture, escalating hints, and, from the student bundle, running top to bottom once answered."""

import os
import re
import tomllib
from pathlib import Path

import nbformat
import pytest
from autograder.authoring.headless import SlicedNotebookClient

from autograder import ASSIGNMENTS
from autograder.specs import load
from autograder.student.explain import explain
from autograder.authoring.notebook_sync import BEGIN_SOLUTION, END_SOLUTION, notebook_path
from autograder.authoring.release import release

REPO = Path(__file__).resolve().parents[1]
COURSE = tomllib.loads((REPO / "lectures" / "course.toml").read_text(encoding="utf-8"))
LECTURES = [unit["name"] for unit in COURSE["unit"] if unit["kind"] == "lecture"]

# A planted misconception: outcode with y pointing down (TOP and BOTTOM swapped).
OUTCODE_Y_DOWN = '''
def outcode(point, window):
    x, y = float(point[0]), float(point[1])
    xmin, ymin, xmax, ymax = (float(v) for v in window)
    code = 0
    if y < ymin:
        code |= 8
    elif y > ymax:
        code |= 4
    if x > xmax:
        code |= 2
    elif x < xmin:
        code |= 1
    return code
'''

# The four fixes of the Euler assignment's planted camera bugs, as a student makes them.
CAMERA_FIXES = [
    ("heading + np.radians(yaw)", "heading + yaw"),
    ("elevation + np.radians(pitch)", "elevation + pitch"),
    ("[[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]]", "[[cos, 0, sin], [0, 1, 0], [-sin, 0, cos]]"),
    ("rig_rotation_x(elevation) @ rig_rotation_y(heading)", "rig_rotation_y(heading) @ rig_rotation_x(elevation)"),
    ("np.column_stack([right_axis, camera_up, -forward])", "np.array([right_axis, camera_up, -forward])"),
]


def source_notebook(assignment):
    return nbformat.read(notebook_path(assignment), as_version=4)


def answered(release_nb, source_nb):
    """The release notebook with every solution cell answered as the source notebook answers it."""
    answers = {
        c.metadata["nbgrader"]["grade_id"]: c.source
        for c in source_nb.cells
        if c.metadata.get("nbgrader", {}).get("solution")
    }
    for cell in release_nb.cells:
        grade_id = cell.metadata.get("nbgrader", {}).get("grade_id")
        if cell.metadata.get("nbgrader", {}).get("solution"):
            lines = answers[grade_id].split("\n")
            cell.source = "\n".join(l for l in lines if l.strip() not in (BEGIN_SOLUTION, END_SOLUTION))
    return release_nb


def execute(nb, folder: Path, bundle: Path):
    """Run ``nb`` in a fresh kernel in ``folder``, importing the bundle's package, drawing off-screen.

    Matplotlib gets Jupyter's inline backend, which draws with Agg (off-screen) and sends PNGs, as
    in JupyterLab; plain ``Agg`` would draw nothing that ``plt.show()`` could send.
    """
    saved = dict(os.environ)
    os.environ.update(
        MPLBACKEND="module://matplotlib_inline.backend_inline",
        VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow",
        PYVISTA_OFF_SCREEN="true",
        PYTHONPATH=str(bundle),
    )
    try:
        SlicedNotebookClient(nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(folder)}}).execute()
    finally:
        os.environ.clear()
        os.environ.update(saved)
    return nb


def outputs_text(cell) -> str:
    parts = []
    for output in cell.get("outputs", []):
        parts.append(output.get("text", ""))
        for kind in ("text/plain", "text/html", "text/markdown"):
            parts.append(str(output.get("data", {}).get(kind, "")))
    return "\n".join(parts)


#: Prose that promises a picture right below it.
PROMISES = re.compile(r"Below, the|picture below|figure below|the picture draws")


def _is_picture(output) -> bool:
    data = output.get("data", {})
    return "image/png" in data or "data:image/png;base64" in str(data.get("text/html", ""))


@pytest.fixture(scope="module")
def bundle(tmp_path_factory):
    return release(tmp_path_factory.mktemp("bundle") / "bundle")


def test_assignments_follow_the_course_order():
    order = [unit["name"] for unit in COURSE["unit"] if unit["kind"] == "assignment"]
    assert order == list(ASSIGNMENTS)


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_notebook_opens_with_objectives_and_its_lecture(assignment):
    opening = source_notebook(assignment).cells[0]
    assert opening.cell_type == "markdown"
    assert "You will be able to" in opening.source
    named = re.findall(r"\]\(\.\./lectures/(\d\d-[a-z-]+)\.html\)", opening.source)
    assert named and set(named) <= set(LECTURES)
    assert "](../conventions.md)" in opening.source


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_hints_escalate_from_a_nudge_to_the_formula_to_the_plan(assignment):
    hints = [c.source for c in source_notebook(assignment).cells if c.source.startswith("<details>")]
    assert hints
    for text in hints:
        nudge, formula, plan = (text.index(f"<summary>Hint {n}") for n in (1, 2, 3))
        assert nudge < formula < plan
        assert text.count("<details>") == text.count("</details>") == 3


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_every_graded_function_has_a_visible_check(assignment):
    sources = [c.source for c in source_notebook(assignment).cells]
    assert [f for f in load(assignment).points if f"check({f})" not in sources] == []


@pytest.mark.slow
@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_answered_notebook_runs_from_the_bundle_with_its_pictures(bundle, assignment):
    folder = bundle / assignment
    nb = answered(nbformat.read(folder / f"{assignment}.ipynb", as_version=4), source_notebook(assignment))
    execute(nb, folder, bundle)  # raises CellExecutionError on the first failing cell
    pictures = [o for c in nb.cells for o in c.get("outputs", []) if _is_picture(o)]
    assert len(pictures) >= 3
    # Wherever the prose promises a picture below, the next code cell that is not the student's
    # answer shows one.
    for index, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown" and PROMISES.search(cell.source):
            shown = next(c for c in nb.cells[index + 1:] if c.cell_type == "code"
                         and not c.metadata.get("nbgrader", {}).get("solution"))
            assert any(_is_picture(o) for o in shown.get("outputs", [])), (
                f"{assignment}: cell {index} promises a picture that the next cell does not show")


@pytest.mark.slow
def test_check_shows_the_diagnosis_of_a_planted_misconception(bundle):
    folder = bundle / "clipping"
    nb = answered(nbformat.read(folder / "clipping.ipynb", as_version=4), source_notebook("clipping"))
    at = next(i for i, c in enumerate(nb.cells) if c.metadata.get("nbgrader", {}).get("grade_id") == "outcode")
    nb.cells[at].source = OUTCODE_Y_DOWN.strip()
    nb.cells = nb.cells[: at + 2]  # up to the check of outcode
    execute(nb, folder, bundle)
    shown = outputs_text(nb.cells[at + 1])
    sentence = explain("top-bottom-swapped").split(". ")[0]
    assert sentence in shown.replace("&#x27;", "'")


@pytest.mark.slow
def test_fixing_the_four_camera_bugs_makes_every_debugging_check_pass(bundle):
    folder = bundle / "euler"
    nb = answered(nbformat.read(folder / "euler.ipynb", as_version=4), source_notebook("euler"))
    rig = next(c for c in nb.cells if c.source.startswith("# A first attempt at an orbiting camera"))
    for wrong, right in CAMERA_FIXES:
        assert wrong in rig.source
        rig.source = rig.source.replace(wrong, right)
    execute(nb, folder, bundle)
    checks = "\n".join(outputs_text(c) for c in nb.cells if "compare(" in c.source and "def compare" not in c.source)
    assert "✓" in checks and "✗" not in checks


@pytest.mark.slow
def test_the_planted_camera_bugs_show_in_the_debugging_checks(bundle):
    folder = bundle / "euler"
    nb = answered(nbformat.read(folder / "euler.ipynb", as_version=4), source_notebook("euler"))
    execute(nb, folder, bundle)
    checks = [outputs_text(c) for c in nb.cells if c.source.startswith(("eye, target", "for theta", "for heading", "for eye"))]
    assert len(checks) == 4 and all("✗" in text for text in checks)
