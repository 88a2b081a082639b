"""The SSL field's geometry, and the questions skills and validations ask of it.

Coordinates: metres, origin at the centre spot, +x towards *their* goal (the one we attack),
+y to the left looking at it. Headings are radians from +x, counter-clockwise.

The derived dimensions (``half_length_m``, ``wall_x_m``, the goals' centres...) are computed
once per geometry, on first use, and then read like fields: skills ask for them many times a
frame.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from workbench.config.params import param

__all__ = ["FieldGeometry"]


# Not slots: the derived dimensions are cached_property values kept in the instance's __dict__
# (computed once; a frozen dataclass's fields and equality are unchanged by them).
@dataclass(frozen=True)
class FieldGeometry:
    field_length_m: float = param(doc="between the goal lines", min=1.0, max=30.0)
    field_width_m: float = param(doc="between the touch lines", min=1.0, max=20.0)
    boundary_width_m: float = param(doc="touch line to wall", min=0.0, max=2.0)
    goal_boundary_width_m: float = param(doc="goal line to wall", min=0.2, max=2.0)
    goal_width_m: float = param(doc="inner width between the posts", min=0.1, max=5.0)
    goal_depth_m: float = param(doc="inner depth", min=0.05, max=1.0)
    goal_height_m: float = param(doc="goal wall height", min=0.05, max=1.0)
    defense_area_width_m: float = param(doc="along the goal line", min=0.1, max=10.0)
    defense_area_depth_m: float = param(doc="into the field", min=0.1, max=5.0)
    penalty_mark_distance_m: float = param(doc="from the goal it faces", min=0.5, max=15.0)
    center_circle_radius_m: float = param(doc="centre circle radius", min=0.1, max=3.0)
    robots_per_team: int = param(doc="robots a team", min=1, max=16)

    @cached_property
    def half_length_m(self) -> float:
        return self.field_length_m / 2

    @cached_property
    def half_width_m(self) -> float:
        return self.field_width_m / 2

    @cached_property
    def their_goal(self) -> tuple[float, float]:
        """Centre of the goal we attack, on its goal line."""
        return (self.half_length_m, 0.0)

    @cached_property
    def our_goal(self) -> tuple[float, float]:
        return (-self.half_length_m, 0.0)

    @cached_property
    def wall_x_m(self) -> float:
        """x of the walls behind the goals."""
        return self.half_length_m + self.goal_boundary_width_m

    @cached_property
    def wall_y_m(self) -> float:
        """y of the walls along the touch lines."""
        return self.half_width_m + self.boundary_width_m

    def in_field(self, x: float, y: float, margin_m: float = 0.0) -> bool:
        """True inside the field lines (lines belong to the field), grown by ``margin_m``."""
        return abs(x) <= self.half_length_m + margin_m and abs(y) <= self.half_width_m + margin_m

    def in_defense_area(self, x: float, y: float, *, ours: bool, margin_m: float = 0.0) -> bool:
        """True inside our (or their) defense area, grown by ``margin_m``."""
        depth_x = -x if ours else x
        return (
            depth_x >= self.half_length_m - self.defense_area_depth_m - margin_m
            and depth_x <= self.half_length_m + margin_m
            and abs(y) <= self.defense_area_width_m / 2 + margin_m
        )
