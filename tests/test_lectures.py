"""The lectures: the course manifest, what every lecture must contain and not contain, the
errata where their topics appear, and the build that executes them into a site and slides."""

from __future__ import annotations

import ast
import asyncio
import importlib.util
import re
import subprocess
import sys
from pathlib import Path

import jupytext
import pytest

from tests.conftest import REPO

LECTURES = REPO / "lectures"
LECTURE_NAMES = ["01-clipping", "02-camera", "03-rotations", "04-matrices", "05-euler-angles",
                 "06-axis-angle", "07-quaternions", "08-interpolation", "09-summary"]
ASSIGNMENT_NAMES = ["clipping", "euler", "arcball", "slerp"]
# Every graded function of the contract: a lecture teaches them but never defines them.
GRADED = {
    "outcode", "clip_line", "clip_polygon",
    "rotation_x", "rotation_y", "rotation_z", "euler_to_matrix", "matrix_to_euler",
    "is_gimbal_lock", "look_at", "orbit_eye", "orthonormalize",
    "quat_multiply", "quat_conjugate", "quat_from_axis_angle", "quat_to_axis_angle",
    "quat_to_matrix", "matrix_to_quat", "quat_rotate", "rotate_axis_angle", "rotation_between",
    "arcball_point", "arcball_quat", "arcball_update",
    "nlerp", "slerp",
}


def _load_build():
    spec = importlib.util.spec_from_file_location("lecture_build", LECTURES / "build.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while being built
    spec.loader.exec_module(module)
    return module


build = _load_build()
COURSE = build.load_course()


def _notebook(name):
    return jupytext.read(LECTURES / f"{name}.md")


def _code_trees(name):
    """The parsed code cells of a lecture (plus ``_figures.py``, which lectures import)."""
    if name == "_figures":
        return [ast.parse((LECTURES / "_figures.py").read_text(encoding="utf-8"))]
    return [ast.parse(c.source) for c in _notebook(name).cells if c.cell_type == "code"]


def _markdown(name):
    return [c.source for c in _notebook(name).cells if c.cell_type == "markdown"]


# --- the manifest ---------------------------------------------------------------------------


def test_manifest_lists_every_lecture_file_in_course_order():
    files = sorted(p.stem for p in LECTURES.glob("[0-9][0-9]-*.md"))
    assert [u.name for u in COURSE.lectures] == LECTURE_NAMES == files


def test_manifest_lists_the_four_assignments_in_order_at_their_notebook_paths():
    assert [u.name for u in COURSE.assignments] == ASSIGNMENT_NAMES
    assert [u.path for u in COURSE.assignments] == [
        REPO / "assignments" / n / f"{n}.ipynb" for n in ASSIGNMENT_NAMES]


def test_manifest_gives_every_unit_a_title():
    assert all(u.title.strip() for u in COURSE.units)


@pytest.mark.parametrize("name", LECTURE_NAMES)
def test_lecture_comes_before_the_assignment_it_leads_to(name):
    order = [(u.kind, u.name) for u in COURSE.units]
    lecture = next(u for u in COURSE.lectures if u.name == name)
    assert order.index(("lecture", name)) < order.index(("assignment", lecture.assignment))


# --- every lecture --------------------------------------------------------------------------


@pytest.mark.parametrize("name", LECTURE_NAMES)
def test_lecture_opens_with_its_questions_and_objectives(name):
    first = _markdown(name)[0]
    assert first.startswith("# ")
    assert "**Questions**" in first and "**Objectives**" in first


@pytest.mark.parametrize("name", LECTURE_NAMES)
def test_lecture_ends_with_a_link_to_its_assignment(name):
    assignment = next(u for u in COURSE.lectures if u.name == name).assignment
    last = _markdown(name)[-1]
    assert f"](../assignments/{assignment}/{assignment}.ipynb)" in last


@pytest.mark.parametrize("name", [*LECTURE_NAMES, "_figures"])
def test_lecture_does_not_import_the_solutions(name):
    imported = set()
    for tree in _code_trees(name):
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                imported |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module:
                imported.add(node.module.split(".")[0])
    assert "solutions" not in imported


@pytest.mark.parametrize("name", [*LECTURE_NAMES, "_figures"])
def test_lecture_defines_no_graded_function(name):
    defined = set()
    for tree in _code_trees(name):
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                defined.add(node.name)
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                defined |= {t.id for t in targets if isinstance(t, ast.Name)}
    assert not defined & GRADED


# --- the errata, said where their topics appear ---------------------------------------------

ERRATA = {
    # id: (lecture, the topic the cell must be about, what the erratum must say)
    "quaternion-matrix-is-for-row-vectors": (
        "07-quaternions", r"1-2y\^2-2z\^2 & 2xy\+2wz",
        r"Erratum: the slides' matrix is for row vectors.*R\(q\)\^\{\\top\}"),
    "x-roll-of-pi-is-a-half-turn": (
        "07-quaternions", r"X-roll of π radians \[90°\]",
        r"Erratum: \"X-roll of π radians \[90°\]\" is a half turn\.\*\* π radians is \*\*180°\*\*"),
    "euler-angles-in-radians-not-degrees": (
        "05-euler-angles", r"R_z\(\\theta_z\)\\,R_y\(\\theta_y\)\\,R_x\(\\theta_x\)",
        r"Erratum.*\*degrees\*.*\*\*radians\*\*"),
}


@pytest.mark.parametrize("erratum", ERRATA)
def test_erratum_is_stated_where_its_topic_appears(erratum):
    name, topic, statement = ERRATA[erratum]
    cells = [c for c in _markdown(name) if re.search(topic, c)]
    assert cells, f"{name} never shows the topic {topic!r}"
    assert any(re.search(statement, c, re.DOTALL) for c in cells)


# --- the build's parts ----------------------------------------------------------------------


def test_sections_become_slides_and_subsections_subslides():
    nb = jupytext.reads("# A\n\ntext\n\n+++\n\n### B\n\n```{code-cell} ipython3\n1\n```\n",
                        fmt="md:myst")
    kinds = [c.metadata["slideshow"]["slide_type"] for c in build.mark_slides(nb).cells]
    assert kinds == ["slide", "subslide", "-"]


@pytest.mark.parametrize("to_root, expected", [
    ("", "[A](assignments/euler.html) and [B](05-euler-angles.html#x)"),
    ("../", "[A](../assignments/euler.html) and [B](../05-euler-angles.html#x)"),
])
def test_links_to_sources_are_pointed_into_the_site(to_root, expected):
    nb = jupytext.reads("[A](../assignments/euler/euler.ipynb) and [B](05-euler-angles.md#x)\n",
                        fmt="md:myst")
    assert build.relink(nb, to_root).cells[0].source.strip() == expected


@pytest.mark.slow
def test_a_failing_lecture_is_reported_with_its_name_and_cell():
    nb = jupytext.reads("# Broken\n\n```{code-cell} ipython3\nx = 1\n```\n\n"
                        "```{code-cell} ipython3\n1 / 0\n```\n", fmt="md:myst")
    unit = build.Unit("lecture", "99-broken", "Broken", "clipping")
    with pytest.raises(build.LectureError, match=r"lecture 99-broken .*cell 3 raised"):
        asyncio.run(build.execute(unit, nb, timeout=60))


# --- the whole build ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """The site and slides, built once by the command ``make lectures`` runs."""
    out = tmp_path_factory.mktemp("lectures")
    run = subprocess.run([sys.executable, str(LECTURES / "build.py"), "--out", str(out)],
                         capture_output=True, text=True, cwd=REPO, timeout=1200)
    assert run.returncode == 0, run.stderr[-4000:]
    return out


@pytest.mark.slow
def test_index_lists_lectures_and_assignments_in_course_order(site):
    index = (site / "index.html").read_text(encoding="utf-8")
    positions = [index.find(u.title) for u in COURSE.units]
    assert -1 not in positions and positions == sorted(positions)
    for name in LECTURE_NAMES:
        assert f'href="{name}.html"' in index and f'href="slides/{name}.slides.html"' in index


@pytest.mark.slow
@pytest.mark.parametrize("name", LECTURE_NAMES)
def test_build_writes_the_executed_lecture_page_with_its_figures(site, name):
    page = (site / f"{name}.html").read_text(encoding="utf-8")
    assert "data:image/png;base64," in page
    assert "Traceback (most recent call last)" not in page


@pytest.mark.slow
@pytest.mark.parametrize("name", LECTURE_NAMES)
def test_build_writes_reveal_slides_with_a_slide_per_section(site, name):
    deck = (site / "slides" / f"{name}.slides.html").read_text(encoding="utf-8")
    sections = sum(1 for c in _markdown(name) if re.match(r"#{1,2} ", c.lstrip()))
    assert "reveal.js" in deck
    assert deck.count("<section") >= sections > 1
