"""The clipping reference: outcodes, Cohen–Sutherland against Liang–Barsky, Sutherland–Hodgman
against Shapely, exact at the window's edges and corners."""

import doctest

import numpy as np
import pytest

import solutions.clipping
from solutions.clipping import BOTTOM, LEFT, RIGHT, TOP, clip_line, clip_polygon, outcode
from tests.oracles import (
    check_clip_line,
    check_clip_polygon,
    check_outcode,
    check_raises_value_error,
)

WINDOW = (0.0, 0.0, 1.0, 1.0)
WIDE = (-2.0, -1.0, 3.0, 2.0)

OUTCODE_CASES = {
    "inside": ((0.5, 0.5), 0),
    "top-left-is-1001": ((-1, 2), TOP | LEFT),
    "top": ((0.5, 1.5), TOP),
    "bottom": ((0.5, -0.5), BOTTOM),
    "right": ((1.5, 0.5), RIGHT),
    "left": ((-0.5, 0.5), LEFT),
    "bottom-right": ((2, -1), BOTTOM | RIGHT),
    "on-left-edge": ((0, 0.5), 0),
    "on-top-edge": ((0.5, 1), 0),
    "on-corner": ((1, 1), 0),
    "int-coordinates": ((1, 0), 0),
    "just-outside-top": ((0.5, np.nextafter(1.0, 2.0)), TOP),
}


@pytest.mark.parametrize("point, expected", OUTCODE_CASES.values(), ids=OUTCODE_CASES.keys())
def test_outcode_sets_the_contract_bits_and_counts_the_boundary_inside(point, expected):
    check_outcode(outcode, point, WINDOW, expected)


LINE_CASES = {
    "inside": ((0.2, 0.3), (0.7, 0.9)),
    "crossing-left-to-right": ((-1, 0.5), (2, 0.5)),
    "crossing-right-to-left": ((2, 0.5), (-1, 0.5)),
    "entering-from-the-top": ((0.5, 3), (0.5, 0.5)),
    "through-two-corners": ((-1, -1), (2, 2)),
    "through-the-other-diagonal": ((-1, 2), (2, -1)),
    "touching-a-corner": ((-0.5, 0.5), (0.5, 1.5)),
    "passing-outside-a-corner": ((-1, 0.5), (0.5, -1)),
    "along-the-bottom-edge": ((-1, 0), (2, 0)),
    "along-the-right-edge-inside": ((1, 0.2), (1, 0.8)),
    "along-the-top-edge-outward": ((0.5, 1), (3, 1)),
    "endpoints-on-edges": ((0, 0.3), (1, 0.6)),
    "endpoint-on-edge-going-out": ((1, 0.5), (2, 0.7)),
    "zero-length-inside": ((0.5, 0.5), (0.5, 0.5)),
    "zero-length-on-the-edge": ((1, 0.5), (1, 0.5)),
    "zero-length-outside": ((2, 2), (2, 2)),
    "both-beyond-one-edge": ((2, -1), (3, 2)),
    "outside-on-two-sides-missing": ((-1, 1.5), (0.5, 3)),
    "outside-on-two-sides-hitting": ((-0.5, 0.2), (0.7, 1.6)),
    "steep-through-window": ((0.3, -5), (0.4, 7)),
    "int-coordinates": ((-1, 0), (1, 1)),
}


@pytest.mark.parametrize("p0, p1", LINE_CASES.values(), ids=LINE_CASES.keys())
def test_clip_line_matches_liang_barsky(p0, p1):
    check_clip_line(clip_line, p0, p1, WINDOW)


@pytest.mark.parametrize("seed", range(40), ids=lambda seed: f"seed-{seed}")
def test_clip_line_matches_liang_barsky_on_random_segments(seed):
    rng = np.random.default_rng(seed)
    p0, p1 = rng.uniform(-4, 5, size=(2, 2))
    check_clip_line(clip_line, tuple(p0), tuple(p1), WIDE, atol=1e-9)


def test_clip_line_returns_a_pair_of_float_arrays():
    q0, q1 = clip_line([0, 0], [1, 1], (0, 0, 2, 2))
    assert all(isinstance(q, np.ndarray) and q.dtype == float and q.shape == (2,) for q in (q0, q1))


def test_clip_line_does_not_change_its_arguments():
    p0 = np.array([-1.0, 0.5])
    clip_line(p0, [2, 0.5], WINDOW)
    assert p0.tolist() == [-1.0, 0.5]


SQUARE = [(0.2, 0.2), (0.8, 0.2), (0.8, 0.8), (0.2, 0.8)]
POLYGON_CASES = {
    "inside": SQUARE,
    "inside-clockwise": SQUARE[::-1],
    "the-window-itself": [(0, 0), (1, 0), (1, 1), (0, 1)],
    "covering-the-window": [(-1, -1), (2, -1), (2, 2), (-1, 2)],
    "covering-clockwise": [(-1, -1), (-1, 2), (2, 2), (2, -1)],
    "fully-outside": [(2, 2), (3, 2), (3, 3)],
    "outside-surrounding-a-corner": [(1.5, 0.5), (2, 2), (0.5, 1.5)],
    "overlapping-a-corner": [(-1, -1), (0.5, -1), (0.5, 0.5), (-1, 0.5)],
    "triangle-through-corners": [(-0.5, -0.5), (1.5, -0.5), (0.5, 1.5)],
    "vertices-on-edges": [(0, 0.5), (0.5, 0), (1, 0.5), (0.5, 1)],
    "edge-along-the-window-edge": [(0, 0.2), (0, 0.8), (-1, 0.5)],
    "touching-at-a-corner": [(1, 1), (2, 1), (1, 2)],
    "touching-along-an-edge": [(1, 0), (2, 0), (2, 1), (1, 1)],
    "int-coordinates": [(-1, 0), (1, 0), (0, 2)],
    "concave-u-two-pieces": [(-0.5, -1), (0.3, -1), (0.3, 0.5), (0.6, 0.5), (0.6, -1),
                             (1.5, -1), (1.5, 2), (-0.5, 2)],
    "concave-u-two-pieces-clockwise": [(-0.5, 2), (1.5, 2), (1.5, -1), (0.6, -1), (0.6, 0.5),
                                       (0.3, 0.5), (0.3, -1), (-0.5, -1)],
    "concave-comb-three-pieces": [(-0.5, 2), (-0.5, 0.5), (0.2, 0.5), (0.2, 2), (0.4, 2),
                                  (0.4, 0.5), (0.6, 0.5), (0.6, 2), (0.8, 2), (0.8, -1),
                                  (1.5, -1), (1.5, 2.5), (-1, 2.5), (-1, 2)],
    "concave-around-a-corner": [(-1, 0.5), (0.5, 0.5), (0.5, -1), (2, -1), (2, 2), (-1, 2)],
    "concave-arms-leaving-by-two-edges": [(0.5, 0.5), (-1, 0.4), (-1, -1), (0.4, -1)],
    "concave-notch-inside": [(0.1, 0.1), (0.9, 0.1), (0.9, 0.9), (0.5, 0.4), (0.1, 0.9)],
}


@pytest.mark.parametrize("vertices", POLYGON_CASES.values(), ids=POLYGON_CASES.keys())
def test_clip_polygon_gives_shapelys_region_in_the_inputs_orientation(vertices):
    check_clip_polygon(clip_polygon, vertices, WINDOW)


def random_simple_polygon(rng, concave):
    """A polygon star-shaped round a random centre: on a circle (convex), or with random radii.

    The angles are jittered from equal steps by less than half a step, so consecutive vertices
    are less than π apart as seen from the centre, and the polygon is simple.
    """
    n = int(rng.integers(3, 12))
    angles = (np.arange(n) + rng.uniform(-0.2, 0.2, n)) * 2 * np.pi / n
    radii = rng.uniform(0.2, 1.5, n) if concave else np.full(n, rng.uniform(0.3, 1.5))
    centre = rng.uniform(-0.5, 1.5, 2)
    return centre + np.column_stack([np.cos(angles), np.sin(angles)]) * radii[:, None]


@pytest.mark.parametrize("orientation", ["counter-clockwise", "clockwise"])
@pytest.mark.parametrize("shape", ["convex", "concave"])
@pytest.mark.parametrize("seed", range(15), ids=lambda seed: f"seed-{seed}")
def test_clip_polygon_matches_shapely_on_random_polygons(seed, shape, orientation):
    rng = np.random.default_rng([seed, shape == "concave"])
    vertices = random_simple_polygon(rng, shape == "concave")
    if orientation == "clockwise":
        vertices = vertices[::-1]
    check_clip_polygon(clip_polygon, vertices, WINDOW)


def test_clip_polygon_returns_an_empty_list_when_nothing_is_inside():
    assert clip_polygon([(2, 2), (3, 2), (3, 3)], WINDOW) == []


def test_clip_polygon_returns_the_inside_polygon_unchanged():
    result = clip_polygon(SQUARE, WINDOW)
    assert [v.tolist() for v in result] == [list(v) for v in SQUARE]


BAD_INPUT = {
    "point-wrong-shape": (outcode, ([1, 2, 3], WINDOW), "point"),
    "point-nan": (outcode, ([np.nan, 0], WINDOW), "point"),
    "point-not-numbers": (outcode, (["a", "b"], WINDOW), "point"),
    "window-wrong-shape": (outcode, ([0, 0], (0, 0, 1)), "window"),
    "window-empty": (outcode, ([0, 0], (1, 0, 0, 1)), "window"),
    "window-infinite": (outcode, ([0, 0], (0, 0, np.inf, 1)), "window"),
    "p0-wrong-shape": (clip_line, ([0], [1, 1], WINDOW), "p0"),
    "p1-infinite": (clip_line, ([0, 0], [np.inf, 1], WINDOW), "p1"),
    "line-window-flat": (clip_line, ([0, 0], [1, 1], (0, 0, 1, 0)), "window"),
    "vertices-too-few": (clip_polygon, ([(0, 0), (1, 1)], WINDOW), "vertices"),
    "vertices-wrong-shape": (clip_polygon, ([(0, 0, 0), (1, 0, 0), (0, 1, 0)], WINDOW), "vertices"),
    "vertices-ragged": (clip_polygon, ([(0, 0), (1,), (0, 1)], WINDOW), "vertices"),
    "vertices-nan": (clip_polygon, ([(0, 0), (1, np.nan), (0, 1)], WINDOW), "vertices"),
    "polygon-window-nan": (clip_polygon, ([(0, 0), (1, 0), (0, 1)], (0, 0, np.nan, 1)), "window"),
}


@pytest.mark.parametrize("func, args, argument", BAD_INPUT.values(), ids=BAD_INPUT.keys())
def test_clipping_bad_input_raises_value_error_naming_the_argument(func, args, argument):
    check_raises_value_error(func, args, argument)


def test_clipping_docstring_examples_hold():
    assert doctest.testmod(solutions.clipping, raise_on_error=True).attempted > 0
