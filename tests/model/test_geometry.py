"""The plane geometry skills share (workbench.model.geometry, exported by workbench.api)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from workbench.api import (
    angle_diff,
    angle_to,
    clamp,
    clamp_point,
    distance,
    goal_bisector,
    goalie_box,
    in_frame,
    line_crossing_y,
    passes_near,
    point_at,
    point_segment_distance,
    rolled_position,
    wrap_angle,
)
from workbench.model.system import load_system

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("a", "wrapped"),
    [(0.0, 0.0), (math.pi, math.pi), (-math.pi, math.pi), (3 * math.pi / 2, -math.pi / 2), (7.0, 7.0 - math.tau)],
)
def test_wrap_angle_lands_in_minus_pi_exclusive_to_pi(a: float, wrapped: float) -> None:
    assert wrap_angle(a) == pytest.approx(wrapped)
    assert -math.pi < wrap_angle(a) <= math.pi


def test_angle_diff_is_the_short_signed_turn() -> None:
    assert angle_diff(math.radians(10), math.radians(350)) == pytest.approx(math.radians(20))
    assert angle_diff(math.radians(350), math.radians(10)) == pytest.approx(math.radians(-20))
    assert angle_diff(1.0, 1.0) == 0.0
    # Exact: the skills' heading errors must not change by a rounding when written with it.
    assert angle_diff(3.0, -2.5) == math.remainder(5.5, math.tau)


def test_distance_and_angle_to() -> None:
    assert distance(1.0, 2.0, 4.0, 6.0) == 5.0
    assert distance(4.0, 6.0, 1.0, 2.0) == 5.0
    assert angle_to(0.0, 0.0, 0.0, 2.0) == pytest.approx(math.pi / 2)
    assert angle_to(1.0, 1.0, 0.0, 1.0) == pytest.approx(math.pi)


def test_clamp_and_clamp_point() -> None:
    assert clamp(5.0, -1.0, 2.0) == 2.0
    assert clamp(-5.0, -1.0, 2.0) == -1.0
    assert clamp(0.5, -1.0, 2.0) == 0.5
    assert clamp_point(5.0, -4.0, 4.5, 3.0) == (4.5, -3.0)
    assert clamp_point(1.0, 2.0, 4.5, 3.0) == (1.0, 2.0)


def test_clamp_returns_what_max_of_min_returns() -> None:
    # The same object as max(low, min(high, value)) for every value, a NaN, a -0.0, an
    # infinity, an int and every tie included: writing a skill's clamp with it changes nothing.
    values = [0.0, -0.0, 1.0, -1.0, 0.5, math.nan, math.inf, -math.inf, 1, 0, -1, 2, 1e-300]
    for value in values:
        for low in values:
            for high in values:
                assert clamp(value, low, high) is max(low, min(high, value)), (value, low, high)


def test_point_at_goes_along_the_heading_and_behind_for_a_negative_distance() -> None:
    x, y = point_at(1.0, 1.0, math.pi / 2, 2.0)
    assert (x, y) == pytest.approx((1.0, 3.0))
    x, y = point_at(1.0, 1.0, 0.0, -0.5)
    assert (x, y) == pytest.approx((0.5, 1.0))


def test_in_frame_gives_along_and_left() -> None:
    # Frame at (1, 1) looking along +y: a point at (0, 3) is 2 ahead and 1 to the left.
    along, left = in_frame(0.0, 3.0, 1.0, 1.0, 0.0, 1.0)
    assert (along, left) == pytest.approx((2.0, 1.0))
    along, left = in_frame(2.0, 0.0, 1.0, 1.0, 0.0, 1.0)
    assert (along, left) == pytest.approx((-1.0, -1.0))


def test_point_segment_distance() -> None:
    assert point_segment_distance(1.0, 1.0, 0.0, 0.0, 2.0, 0.0) == pytest.approx((1.0, 0.5))
    assert point_segment_distance(-3.0, 4.0, 0.0, 0.0, 2.0, 0.0) == pytest.approx((5.0, 0.0))
    assert point_segment_distance(5.0, 0.0, 0.0, 0.0, 2.0, 0.0) == pytest.approx((3.0, 1.0))
    assert point_segment_distance(3.0, 4.0, 0.0, 0.0, 0.0, 0.0) == pytest.approx((5.0, 0.0))


def test_passes_near_only_between_the_ends() -> None:
    assert passes_near(0.0, 0.0, 2.0, 0.0, 1.0, 0.1, 0.2)
    assert not passes_near(0.0, 0.0, 2.0, 0.0, 1.0, 0.3, 0.2)
    assert not passes_near(0.0, 0.0, 2.0, 0.0, 2.1, 0.0, 0.2)  # beyond the end: not in the way
    assert not passes_near(0.0, 0.0, 2.0, 0.0, 0.0, 0.1, 0.2)  # at the start


def test_line_crossing_y() -> None:
    s = math.sqrt(0.5)
    assert line_crossing_y(0.0, 0.0, -s, s, -2.0) == pytest.approx(2.0)
    assert line_crossing_y(1.0, 0.5, 1.0, 0.0, 4.5) == 0.5


def test_goal_bisector_straight_in_front_and_from_the_side() -> None:
    # In front of the goal's middle: straight at it, each post 45 degrees off at 1 m from a 2 m goal.
    bisector, half = goal_bisector(-3.0, 0.0, -4.0, 1.0)
    assert abs(bisector) == pytest.approx(math.pi)
    assert half == pytest.approx(math.pi / 4)
    # From the side, the bisector splits the posts' angle in two equal parts.
    x, y = -2.0, 1.5
    bisector, half = goal_bisector(x, y, -4.0, 0.5)
    to_left, to_right = angle_to(x, y, -4.0, 0.5), angle_to(x, y, -4.0, -0.5)
    assert abs(angle_diff(to_left, bisector)) == pytest.approx(half)
    assert abs(angle_diff(to_right, bisector)) == pytest.approx(half)
    assert angle_diff(to_left, bisector) == pytest.approx(-angle_diff(to_right, bisector))


def test_goalie_box_is_inside_our_defense_area() -> None:
    field = load_system(REPO / "params" / "system.yaml").field
    x_lo, x_hi, y_max = goalie_box(field, robot_radius_m=0.09, margin_m=0.03)
    assert x_lo == pytest.approx(-field.half_length_m + 0.1)
    assert x_hi == pytest.approx(-field.half_length_m + field.defense_area_depth_m - 0.03)
    assert y_max == pytest.approx(field.defense_area_width_m / 2 - 0.03)
    for x, y in ((x_lo, y_max), (x_hi, -y_max)):
        assert field.in_defense_area(x, y, ours=True)


def test_rolled_position_slows_to_a_stop() -> None:
    # 2 m/s at 0.5 m/s^2 stops after 4 s and 4 m; later times stay there.
    assert rolled_position(0.0, 0.0, 2.0, 0.0, 1.0, 0.5) == pytest.approx((1.75, 0.0))
    assert rolled_position(0.0, 0.0, 0.0, -2.0, 4.0, 0.5) == pytest.approx((0.0, -4.0))
    assert rolled_position(0.0, 0.0, 0.0, -2.0, 10.0, 0.5) == pytest.approx((0.0, -4.0))
    assert rolled_position(1.0, 1.0, 0.0, 0.0, 3.0, 0.5) == (1.0, 1.0)
    assert rolled_position(0.0, 0.0, 1.0, 0.0, 3.0, 0.0) == pytest.approx((3.0, 0.0))
