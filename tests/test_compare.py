"""Do the comparisons accept every right answer the contract allows, and say what is wrong?"""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from autograder.student.compare import COMPARISONS, Raised, compare, same


def euler_matrix(angles, order: str = "xyz") -> np.ndarray:
    """The matrix of extrinsic Euler angles, built independently of the reference (SciPy's
    lower-case orders are extrinsic: ``"xyz"`` is ``Rz(c) @ Ry(b) @ Rx(a)``)."""
    return Rotation.from_euler(order, angles).as_matrix()


SQUARE = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
#: Sutherland–Hodgman's answer for two legs cut off by the top edge: pieces joined by bridges.
BRIDGED = [(0.5, 3.0), (0.5, 1.0), (1.5, 1.0), (1.5, 3.0), (2.5, 3.0), (2.5, 1.0), (3.5, 1.0),
           (3.5, 3.0)]
TWO_PIECES_OTHER_BRIDGE = [(2.5, 1.0), (3.5, 1.0), (3.5, 3.0), (2.5, 3.0), (1.5, 3.0),
                           (0.5, 3.0), (0.5, 1.0), (1.5, 1.0), (1.5, 3.0), (2.5, 3.0)]


def test_a_quaternion_and_its_negative_are_one_rotation():
    assert compare("quaternion", [0.0, 0.6, 0.0, 0.8], [0.0, -0.6, 0.0, -0.8]).ok


def test_signed_quaternion_rejects_the_negative_and_says_so():
    verdict = compare("quaternion_signed", [0.0, 0.6, 0.0, 0.8], [0.0, -0.6, 0.0, -0.8])
    assert not verdict.ok and "−q" in verdict.message


def test_quaternion_message_gives_the_rotation_angle_between():
    half = [0.0, 0.0, math.sin(0.25), math.cos(0.25)]
    verdict = compare("quaternion", [0.0, 0.0, math.sin(0.5), math.cos(0.5)], half)
    assert not verdict.ok and "differ by 0.5 rad" in verdict.message


def test_shape_is_checked_before_values():
    verdict = compare("rotation_matrix", np.eye(3), np.ones(3))
    assert verdict.message == "expected shape (3, 3), got shape (3,)"


@pytest.mark.parametrize("value, words", [
    ("abc", "got a str"), ({"a": 1}, "got a dict"), ([True, False, True], "booleans"),
    ([1 + 2j, 0, 0], "complex"), (None, "returned None"), ([1.0, math.nan, 0.0], "NaN"),
    ([1.0, math.inf, 0.0], "infinity"), ([[1.0], [2.0, 3.0]], "not an array of numbers"),
    (Raised("ZeroDivisionError", "division by zero"), "raised ZeroDivisionError"),
], ids=["str", "dict", "bools", "complex", "none", "nan", "inf", "ragged", "raised"])
def test_a_bad_value_fails_with_a_clear_message(value, words):
    verdict = compare("array", [1.0, 2.0, 3.0], value)
    assert not verdict.ok and words in verdict.message


@pytest.mark.parametrize("kind", sorted(COMPARISONS))
def test_no_comparison_raises_on_an_object_it_cannot_read(kind):
    verdict = compare(kind, [1.0, 0.0, 0.0, 0.0], object())
    assert verdict.ok is False and verdict.message


def test_values_use_the_stated_tolerances():
    assert compare("array", [1.0], [1.0 + 5e-10], atol=1e-9, rtol=0).ok
    assert not compare("array", [1.0], [1.0 + 5e-9], atol=1e-9, rtol=0).ok
    assert compare("array", [1000.0], [1000.0 + 5e-5], atol=0, rtol=1e-7).ok


def test_int_comparison_refuses_a_float():
    assert not compare("int", 9, 9.0).ok
    assert compare("int", 9, np.int64(9)).ok


def test_int_message_shows_the_bits():
    assert compare("int", 9, 6).message == "expected 9 (1001), got 6 (0110)"


def test_bool_comparison_refuses_an_int():
    assert not compare("bool", True, 1).ok
    assert compare("bool", True, np.bool_(True)).ok


def test_euler_angles_are_judged_through_their_matrix():
    locked = [0.4, math.pi / 2, -0.7]
    other = [0.0, math.pi / 2, -1.1]  # the same matrix: at lock only a − c matters (order xyz)
    assert np.allclose(euler_matrix(locked), euler_matrix(other))
    assert compare("euler", locked, other, order="xyz").ok


def test_euler_angles_outside_the_ranges_are_refused():
    verdict = compare("euler", [0.1, 0.2, 0.3], [0.1, 0.2, 0.3 + 2 * math.pi], order="xyz")
    assert not verdict.ok and "outside [−π, π]" in verdict.message


def test_euler_middle_angle_outside_its_range_is_refused():
    angles = [2.5, 2.0, -3.0]
    folded = [2.5 - math.pi, math.pi - 2.0, -3.0 + math.pi]
    assert np.allclose(euler_matrix(angles), euler_matrix(folded))
    assert not compare("euler", folded, angles, order="xyz").ok


def test_axis_angle_at_angle_zero_takes_any_axis():
    assert compare("axis_angle", ([1.0, 0.0, 0.0], 0.0), ([0.0, 0.0, 1.0], 0.0)).ok


def test_axis_angle_at_a_half_turn_takes_the_axis_up_to_sign():
    assert compare("axis_angle", ([0.0, 1.0, 0.0], math.pi), ([0.0, -1.0, 0.0], math.pi)).ok


def test_axis_angle_elsewhere_refuses_the_opposite_axis():
    verdict = compare("axis_angle", ([0.0, 1.0, 0.0], 1.0), ([0.0, -1.0, 0.0], 1.0))
    assert not verdict.ok and "opposite way" in verdict.message


def test_axis_angle_checks_a_tiny_angle_relatively():
    assert not compare("axis_angle", ([1.0, 0.0, 0.0], 1e-10), ([1.0, 0.0, 0.0], 0.0),
                       atol=1e-20, rtol=1e-6).ok


def test_axis_angle_refuses_a_non_unit_axis():
    verdict = compare("axis_angle", ([1.0, 0.0, 0.0], 1.0), ([2.0, 0.0, 0.0], 1.0))
    assert not verdict.ok and "length" in verdict.message


def test_segment_direction_matters():
    verdict = compare("segment_or_none", ([0.0, 1.0], [4.0, 1.0]), ([4.0, 1.0], [0.0, 1.0]))
    assert not verdict.ok and "wrong way" in verdict.message


@pytest.mark.parametrize("returned", [None, ([4.0, 3.0], [4.0, 3.0])], ids=["none", "point-twice"])
def test_a_touching_segment_may_be_none_or_the_point_twice(returned):
    assert compare("segment_or_none", None, returned, touch=[4.0, 3.0]).ok


def test_a_touching_segment_refuses_another_point():
    assert not compare("segment_or_none", None, ([4.0, 2.0], [4.0, 3.0]), touch=[4.0, 3.0]).ok


def test_none_is_refused_where_part_of_the_segment_is_visible():
    verdict = compare("segment_or_none", ([0.0, 1.0], [4.0, 1.0]), None)
    assert not verdict.ok and "part of the segment is visible" in verdict.message


def test_a_polygon_may_start_at_any_vertex():
    assert compare("polygon_region", SQUARE, SQUARE[2:] + SQUARE[:2]).ok


def test_a_polygon_may_repeat_consecutive_vertices():
    repeated = [SQUARE[0], SQUARE[0], SQUARE[1], SQUARE[2], SQUARE[2], SQUARE[3]]
    assert compare("polygon_region", SQUARE, repeated).ok


def test_a_polygon_may_join_its_pieces_with_other_bridges():
    assert compare("polygon_region", BRIDGED, TWO_PIECES_OTHER_BRIDGE).ok


def test_a_polygon_may_be_an_array():
    assert compare("polygon_region", BRIDGED, np.array(BRIDGED)).ok


def test_the_wrong_orientation_is_rejected():
    verdict = compare("polygon_region", SQUARE, SQUARE[::-1])
    assert not verdict.ok and "other way round" in verdict.message


def test_the_wrong_orientation_of_a_bridged_polygon_is_rejected():
    assert not compare("polygon_region", BRIDGED, BRIDGED[::-1]).ok


def test_a_different_region_with_the_same_area_is_rejected():
    shifted = [(x + 0.5, y) for x, y in SQUARE]
    verdict = compare("polygon_region", SQUARE, shifted)
    assert not verdict.ok and "different region" in verdict.message


def test_one_piece_of_a_bridged_polygon_is_not_enough():
    assert not compare("polygon_region", BRIDGED, BRIDGED[:4]).ok


def test_an_empty_clip_may_be_a_degenerate_outline():
    assert compare("polygon_region", [], [(4.0, 3.0), (4.0, 3.0), (4.0, 3.0)]).ok


def test_an_empty_clip_refuses_a_polygon_with_area():
    assert not compare("polygon_region", [], SQUARE).ok


def test_shortest_arc_accepts_any_half_turn_perpendicular_for_opposite_directions():
    options = {"u": [1.0, 0.0, 0.0], "v": [-1.0, 0.0, 0.0]}
    about_y, about_yz = [0.0, 1.0, 0.0, 0.0], [0.0, math.sqrt(0.5), math.sqrt(0.5), 0.0]
    assert compare("shortest_arc", about_y, about_yz, **options).ok


def test_shortest_arc_refuses_a_longer_turn_onto_v():
    options = {"u": [1.0, 0.0, 0.0], "v": [0.0, 1.0, 0.0]}
    half_turn_about_bisector = [math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0]  # also takes x to y
    verdict = compare("shortest_arc", None, half_turn_about_bisector, **options)
    assert not verdict.ok and "shortest arc" in verdict.message


def test_quaternion_path_accepts_each_row_up_to_sign():
    rows = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.6, 0.8]])
    assert compare("quaternion_path", rows, rows * np.array([[1.0], [-1.0]])).ok


def test_quaternion_path_names_the_wrong_row():
    rows = np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.6, 0.8]])
    verdict = compare("quaternion_path", rows, np.array([[0.0, 0.0, 0.0, 1.0], [0.0, 0.6, 0.0, 0.8]]))
    assert not verdict.ok and verdict.message.startswith("row 1")


def test_raises_accepts_the_named_exception_only():
    assert compare("raises", "ValueError", Raised("ValueError")).ok
    assert not compare("raises", "ValueError", Raised("TypeError")).ok
    assert not compare("raises", "ValueError", [0.0, 0.0, 0.0, 1.0]).ok


def test_same_lets_nan_agree_with_nan():
    assert same("array", [math.nan, 1.0], [math.nan, 2.0])
    assert not same("array", [math.nan, 1.0], [0.0, 1.0])


def test_unknown_kind_is_a_failed_verdict():
    assert not compare("no-such-kind", 1, 1).ok


def test_the_text_of_a_value_follows_numpys_print_options_though_it_is_kept():
    from autograder.student.compare import _cached_array_line, _fmt

    value = np.array([0.5, -2.0])
    plain = _fmt(value)
    assert _fmt(value) == plain == "[ 0.5, -2. ]"
    with np.printoptions(sign="+"):
        assert _fmt(value) == "[+0.5, -2. ]"
    assert _fmt(value) == plain
    _cached_array_line.cache_clear()
    _fmt(np.zeros(1000))              # a large answer is written out, never kept
    assert _cached_array_line.cache_info().currsize == 0
