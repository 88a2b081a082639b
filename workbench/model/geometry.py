"""Plane geometry for skills, on plain floats (and the field's dimensions): angles in radians,
lengths in metres.

Each helper is the one place a calculation that several skills make is written; skills reach
them through ``workbench.api``. They keep the order of the floating-point operations the
skills used to write out, so that moving a calculation here changes no result. ``wrap_angle``
and ``TAU`` also serve vision and motion control.

The eight a skill calls most (``clamp``, ``clamp_point``, ``distance``, ``angle_to``,
``point_at``, ``in_frame``, ``point_segment_distance``, ``passes_near``: a few hundred calls a
frame in a crowd) are compiled: ``geometry.c`` beside this module, built at install
(``workbench.model._geometry``), is their one implementation, plain C that reads as the Python
did; ``help()`` on each gives its documentation. The rest are below.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from workbench import native_build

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

if TYPE_CHECKING:  # their types: _geometry.pyi
    from workbench.model._geometry import (
        angle_to,
        clamp,
        clamp_point,
        distance,
        in_frame,
        passes_near,
        point_at,
        point_segment_distance,
    )
else:
    _geometry = native_build.load_extension("workbench.model._geometry", native_build.GEOMETRY_SOURCES)
    clamp = _geometry.clamp
    clamp_point = _geometry.clamp_point
    distance = _geometry.distance
    angle_to = _geometry.angle_to
    point_at = _geometry.point_at
    in_frame = _geometry.in_frame
    point_segment_distance = _geometry.point_segment_distance
    passes_near = _geometry.passes_near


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
