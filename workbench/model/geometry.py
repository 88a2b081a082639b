"""Small 2D helpers for skills: plain floats, no allocation beyond a tuple."""

from __future__ import annotations

import math

__all__ = ["angle_diff", "angle_to", "distance", "point_segment_distance", "wrap_angle"]

TAU = 2 * math.pi


def wrap_angle(a: float) -> float:
    """The angle in (-pi, pi]."""
    a = math.fmod(a + math.pi, TAU)
    if a <= 0:
        a += TAU
    return a - math.pi


def angle_diff(a: float, b: float) -> float:
    """Signed smallest rotation from b to a."""
    return wrap_angle(a - b)


def distance(ax: float, ay: float, bx: float, by: float) -> float:
    return math.hypot(ax - bx, ay - by)


def angle_to(ax: float, ay: float, bx: float, by: float) -> float:
    """Heading of the direction from a to b."""
    return math.atan2(by - ay, bx - ax)


def point_segment_distance(
    px: float, py: float, ax: float, ay: float, bx: float, by: float
) -> tuple[float, float]:
    """(distance from p to segment ab, position 0..1 of the closest point along ab)."""
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length2))
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy)), t
