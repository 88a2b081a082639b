"""Plane geometry for skills, on plain floats (and the field's dimensions): angles in radians,
lengths in metres.

Each helper is the one place a calculation that several skills make is written; skills reach
them through ``workbench.api``. They keep the order of the floating-point operations the
skills used to write out, so that moving a calculation here changes no result. ``wrap_angle``
and ``TAU`` also serve vision and motion control.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from workbench.model.field import FieldGeometry

__all__ = [
    "TAU",
    "angle_diff",
    "angle_to",
    "clamp",
    "clamp_point",
    "distance",
    "goal_bisector",
    "goalie_box",
    "in_frame",
    "line_crossing_y",
    "passes_near",
    "point_at",
    "point_segment_distance",
    "wrap_angle",
]

TAU = 2 * math.pi


def wrap_angle(a: float) -> float:
    """The angle ``a`` (radians) wrapped into (-pi, pi]."""
    a = math.fmod(a + math.pi, TAU)
    if a <= 0:
        a += TAU
    return a - math.pi


def angle_diff(a: float, b: float) -> float:
    """Signed smallest rotation (radians, in [-pi, pi]) that turns heading ``b`` into ``a``.

    ``math.remainder`` is exact, so ``abs(angle_diff(want, heading))`` is the plain heading
    error the skills compare with their tolerances.
    """
    return math.remainder(a - b, TAU)


def distance(ax: float, ay: float, bx: float, by: float) -> float:
    """Metres between (ax, ay) and (bx, by)."""
    return math.hypot(ax - bx, ay - by)


def angle_to(ax: float, ay: float, bx: float, by: float) -> float:
    """Heading (radians) of the direction from (ax, ay) to (bx, by)."""
    return math.atan2(by - ay, bx - ax)


def clamp(value: float, low: float, high: float) -> float:
    """``value`` limited to [low, high] (``low <= high``): ``max(low, min(high, value))``.

    Written as the comparisons those builtins make (``min`` keeps its first argument unless
    the next is smaller, ``max`` unless the next is larger), so a NaN, a -0.0 and ties give
    exactly what min/max give, at a fraction of their call cost.
    """
    below_high = value if value < high else high
    return below_high if below_high > low else low


def clamp_point(x: float, y: float, half_x_m: float, half_y_m: float) -> tuple[float, float]:
    """(x, y) moved into the box |x| <= half_x_m, |y| <= half_y_m centred on the origin (the
    field's centre): how a skill keeps a target inside the field lines."""
    return clamp(x, -half_x_m, half_x_m), clamp(y, -half_y_m, half_y_m)


def point_at(x: float, y: float, heading_rad: float, distance_m: float) -> tuple[float, float]:
    """The point ``distance_m`` from (x, y) along ``heading_rad``; a negative distance is
    behind. ``point_at(ball.x, ball.y, h, -contact_m)`` is where a robot's centre goes to
    hold the ball in its mouth facing ``h``."""
    return x + math.cos(heading_rad) * distance_m, y + math.sin(heading_rad) * distance_m


def in_frame(px: float, py: float, ox: float, oy: float, ux: float, uy: float) -> tuple[float, float]:
    """(along_m, left_m): the point (px, py) in the frame at (ox, oy) whose x axis is the unit
    vector (ux, uy): how far ahead of the origin it lies, and how far to the left of that axis."""
    rx, ry = px - ox, py - oy
    return rx * ux + ry * uy, -rx * uy + ry * ux


def point_segment_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> tuple[float, float]:
    """(metres from p to the segment ab, position 0..1 along ab of its point nearest p)."""
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0, 1.0)
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy)), t


def passes_near(ax: float, ay: float, bx: float, by: float, px: float, py: float, radius_m: float) -> bool:
    """Whether the straight way from (ax, ay) to (bx, by) passes within ``radius_m`` of
    (px, py) somewhere strictly between its ends: a robot driving it would run into a ball
    or a robot standing there (one at either end is not in the way)."""
    miss_m, t = point_segment_distance(px, py, ax, ay, bx, by)
    return miss_m < radius_m and 0.0 < t < 1.0


def line_crossing_y(x: float, y: float, ux: float, uy: float, line_x_m: float) -> float:
    """Where the path from (x, y) along the unit direction (ux, uy) crosses the line
    x = ``line_x_m`` (a goal line, a goalie's line); ``ux`` must not be 0."""
    return y + uy * (line_x_m - x) / ux


def goal_bisector(x: float, y: float, goal_x_m: float, half_width_m: float) -> tuple[float, float]:
    """(bisector_rad, half_angle_rad) of the angle the posts of a goal make, seen from (x, y).

    The goal is the segment x = ``goal_x_m``, |y| <= ``half_width_m``: the bisector is the
    heading from (x, y) that splits it in two equal angles (a shot's best line, a defender's
    best place), the half angle what each side of it spans.
    """
    left = math.atan2(half_width_m - y, goal_x_m - x)
    right = math.atan2(-half_width_m - y, goal_x_m - x)
    spread = math.remainder(left - right, TAU)
    return right + spread / 2, abs(spread) / 2


def goalie_box(field: FieldGeometry, *, robot_radius_m: float, margin_m: float) -> tuple[float, float, float]:
    """(x_lo_m, x_hi_m, y_max_m): where a goalie's centre keeps to, inside our defense area.

    From just off our goal line (a robot radius and 1 cm: never in the goal) to ``margin_m``
    inside the area's front edge, and within ``margin_m`` of its sides.
    """
    x_lo = -field.half_length_m + robot_radius_m + 0.01
    x_hi = -field.half_length_m + field.defense_area_depth_m - margin_m
    return x_lo, x_hi, field.defense_area_width_m / 2 - margin_m
