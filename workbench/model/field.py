"""The SSL field's geometry, and the questions skills and validations ask of it.

Coordinates: metres, origin at the centre spot, +x towards *their* goal (the one we attack),
+y to the left looking at it. Headings are radians from +x, counter-clockwise.

The derived dimensions (``half_length_m``, ``wall_x_m``, the goals' centres...) are computed
once, when a geometry is made, and then read like fields: skills ask for them many times a frame.
"""

from __future__ import annotations

from dataclasses import dataclass

from workbench.config.params import param

__all__ = ["FieldGeometry"]


class _Dimensions:
    """What :class:`FieldGeometry` derives from its parameters: computed once, when it is made
    (``__post_init__``), and then read like its fields (skills ask for them many times a frame;
    a property would compute them again every time)."""

    half_length_m: float
    half_width_m: float
    their_goal: tuple[float, float]  # centre of the goal we attack, on its goal line
    our_goal: tuple[float, float]
    wall_x_m: float  # x of the walls behind the goals
    wall_y_m: float  # y of the walls along the touch lines


# Not slots: the derived dimensions live in the instance's __dict__ beside the fields (a frozen
# dataclass's fields, equality, hash and repr are the parameters alone).
@dataclass(frozen=True)
class FieldGeometry(_Dimensions):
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

    def __post_init__(self) -> None:
        half_length_m, half_width_m = self.field_length_m / 2, self.field_width_m / 2
        derived = {
            "half_length_m": half_length_m,
            "half_width_m": half_width_m,
            "their_goal": (half_length_m, 0.0),
            "our_goal": (-half_length_m, 0.0),
            "wall_x_m": half_length_m + self.goal_boundary_width_m,
            "wall_y_m": half_width_m + self.boundary_width_m,
        }
        for name, value in derived.items():
            object.__setattr__(self, name, value)  # frozen: set once, here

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
