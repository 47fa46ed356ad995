"""The pictures the assignment notebooks draw of their cells' results: what each shows, that
nothing is drawn while grading, and that the grader's children start with the modules the
notebooks import."""

import ast
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import matplotlib
import nbformat
import numpy as np
import pytest

matplotlib.use("Agg")

from autograder.authoring.notebook_sync import notebook_path  # noqa: E402
from autograder.sandbox.zygote import PRELOAD  # noqa: E402
from autograder.student import notebook_pictures as pictures  # noqa: E402
from autograder.student.render import figure_png  # noqa: E402
from solutions.clipping import clip_line, clip_polygon  # noqa: E402
from solutions.slerp import slerp  # noqa: E402
from autograder import ASSIGNMENTS  # noqa: E402

PNG = b"\x89PNG"
REPO = Path(__file__).resolve().parents[1]
WINDOW = (0.0, 0.0, 4.0, 3.0)


def _thick_lines(ax):
    return [line for line in ax.get_lines() if line.get_linewidth() == 3]


def test_the_segments_picture_draws_every_segment_and_only_the_visible_parts_thick():
    segments = np.array([[(-1.0, 1.0), (5.0, 1.0)],    # across: clipped to (0, 1)-(4, 1)
                         [(-2.0, -2.0), (-1.0, -1.0)],  # outside: nothing kept
                         [(1.0, 1.0), (2.0, 2.0)]])     # inside: kept whole
    visible = [clip_line(p0, p1, WINDOW) for p0, p1 in segments]
    assert visible[1] is None
    figure = pictures.clipped_segments_picture(WINDOW, segments, visible)
    ax = figure.axes[0]
    assert len(ax.get_lines()) == 5 and len(_thick_lines(ax)) == 2
    assert np.allclose(_thick_lines(ax)[0].get_xydata(), [(0.0, 1.0), (4.0, 1.0)])
    assert figure_png(figure).startswith(PNG)


def test_the_polygon_picture_fills_the_input_and_the_clipped_part_and_survives_an_empty_one():
    window = (0.0, 0.0, 4.0, 2.0)
    triangle = [(1.0, 1.0), (5.0, 1.0), (1.0, 5.0)]
    clipped = np.array(clip_polygon(triangle, window))
    figure = pictures.clipped_polygon_picture(window, triangle, clipped)
    ax = figure.axes[0]
    assert [p.get_label() for p in ax.patches[1:]] == ["input", "clipped"]
    # The outline closes on the first vertex, wherever the clipper starts.
    outline = ax.get_lines()[0].get_xydata()
    assert len(outline) == len(clipped) + 1 and np.allclose(outline[0], outline[-1])
    nothing = pictures.clipped_polygon_picture(window, [(5, 5), (6, 5), (6, 6)], np.empty((0, 2)))
    assert [p.get_label() for p in nothing.axes[0].patches[1:]] == ["input"]
    assert figure_png(nothing).startswith(PNG)


def test_the_ndc_picture_labels_the_divided_first_vertices():
    clipped = np.array([[-0.3, 0.0, 0.2], [0.8, 0.0, 0.9], [0.1, 0.0, -1.0]])
    divided = np.array([[-0.3, 0.0, 0.2], [0.8, 0.0, 0.9], [0.25, 0.0, 2.1]])
    figure = pictures.ndc_picture(clipped, divided)
    labels = [text.get_text() for text in figure.axes[0].texts]
    assert labels == ["A′", "B′", "C′"]
    dashed = figure.axes[0].get_lines()[0].get_xydata()
    assert np.allclose(dashed, divided[[0, 1, 2, 0]][:, [0, 2]])


def test_the_chord_picture_draws_the_three_interpolations_and_the_two_turns():
    ts = np.linspace(0, 1, 5)
    points = np.column_stack([np.cos(ts), np.sin(ts)])
    figure = pictures.chord_picture(ts, points, points, points, ts, ts)
    plane, turned = figure.axes
    assert len(plane.get_lines()) == 4 and len(turned.get_lines()) == 2
    assert np.allclose(turned.get_lines()[1].get_ydata(), np.degrees(ts))


def test_step_turns_treat_q_and_minus_q_as_one_orientation():
    q = np.array([0.0, 0.0, np.sin(np.pi / 4), np.cos(np.pi / 4)])   # 90° about z
    identity = np.array([0.0, 0.0, 0.0, 1.0])
    assert np.allclose(pictures.step_turns([identity, q, -q, 2 * identity]),
                       [np.pi / 2, 0.0, np.pi / 2])


def test_the_turn_rate_picture_shows_slerps_jump_at_a_key():
    keys = [np.array([0.0, 0.0, 0.0, 1.0]), np.array([0.0, 0.0, np.sin(0.5), np.cos(0.5)]),
            np.array([np.sin(0.5), 0.0, 0.0, np.cos(0.5)])]
    samples = 10
    path = np.vstack([slerp(keys[i], keys[i + 1], np.linspace(0, 1, samples, endpoint=False))
                      for i in range(2)] + [keys[-1][None]])
    figure = pictures.turn_rate_picture({"slerp key to key": path}, samples)
    line = figure.axes[0].get_lines()[0]
    assert line.get_label() == "slerp key to key" and len(line.get_xdata()) == 2 * samples
    # Constant speed on each piece: one turn per step on each side of the key.
    rates = line.get_ydata()
    assert np.allclose(rates[:samples], rates[0]) and np.allclose(rates[samples:], rates[-1])


def test_nothing_is_drawn_while_grading(monkeypatch):
    monkeypatch.setenv("ROTKIT_GRADING", "1")
    assert pictures.clipped_segments_picture(WINDOW, [], []) is None
    assert pictures.clipped_polygon_picture(WINDOW, [], []) is None
    assert pictures.ndc_picture([], []) is None
    assert pictures.chord_picture([], [], [], [], [], []) is None
    assert pictures.turn_rate_picture({}, 10) is None


def _student_modules(source: str) -> set[str]:
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return set()
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return {name for name in names if re.match(r"autograder\.student(\.|$)", name)}


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_the_grader_children_start_with_the_modules_the_notebook_imports(assignment):
    # Every child runs every cell: a module of the student package a cell imports is imported
    # once in the fork server instead (the comparisons alone take about 17 ms).
    notebook = nbformat.read(notebook_path(assignment), as_version=4)
    imported = set().union(*(_student_modules(cell.source) for cell in notebook.cells
                             if cell.cell_type == "code"))
    assert imported, "the notebook imports the student package"
    assert imported <= set(PRELOAD), sorted(imported - set(PRELOAD))


def test_a_graded_notebook_imports_no_module_of_the_kit_the_fork_server_has_not(tmp_path):
    # Run as the grader's child runs a hand-in (ROTKIT_GRADING=1, the fork server's modules
    # imported first): the entry points' lazy imports (check's, gimbal_picture's) count too.
    script = tmp_path / "run.py"
    script.write_text(textwrap.dedent("""
        import os, sys
        os.environ["ROTKIT_GRADING"] = "1"
        import matplotlib
        matplotlib.use("Agg")
        from autograder.sandbox.zygote import PRELOAD
        for name in PRELOAD:
            __import__(name)
        from autograder.notebook import load_program
        from autograder.authoring.notebook_sync import notebook_path
        for assignment in sys.argv[1:]:
            before = set(sys.modules)
            namespace = {"__name__": "submission"}
            for cell in load_program(notebook_path(assignment)).cells:
                if not cell.autograder_tests:
                    try:
                        exec(compile(cell.source, cell.label, "exec"), namespace)
                    except Exception:
                        pass
            late = sorted(m for m in set(sys.modules) - before if m.startswith("autograder"))
            print(assignment, *late, file=sys.stderr)
    """))
    run = subprocess.run([sys.executable, str(script), *ASSIGNMENTS], capture_output=True,
                         text=True, timeout=300, cwd=REPO)
    assert run.returncode == 0, run.stderr[-2000:]
    lines = [line.split() for line in run.stderr.splitlines() if line.split()[:1] and
             line.split()[0] in ASSIGNMENTS]
    assert [line[0] for line in lines] == list(ASSIGNMENTS)
    assert all(len(line) == 1 for line in lines), lines
