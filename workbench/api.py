"""The public names skills and plays' code may use: import from here, nothing deeper.

from workbench.api import Skill, param, time_to_reach
"""

from workbench.config.params import param
from workbench.model.destination import Destination
from workbench.model.field import FieldGeometry
from workbench.model.geometry import (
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
    wrap_angle,
)
from workbench.model.system import BallConstants, RobotConstants, SystemParams
from workbench.model.world import Team
from workbench.runtime.motion import rolled_position, time_to_distance, time_to_reach
from workbench.runtime.navigation import BALL_ZONE_M
from workbench.runtime.skill import DebugDraw, Skill, Strategy, VisionTimer
from workbench.runtime.skill_set import SkillSet
from workbench.runtime.vision import BallObservation, RobotObservation, VisionFrame

__all__ = [
    "BALL_ZONE_M",
    "BallConstants",
    "BallObservation",
    "DebugDraw",
    "Destination",
    "FieldGeometry",
    "RobotConstants",
    "RobotObservation",
    "Skill",
    "SkillSet",
    "Strategy",
    "SystemParams",
    "Team",
    "VisionFrame",
    "VisionTimer",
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
    "param",
    "point_at",
    "point_segment_distance",
    "rolled_position",
    "time_to_distance",
    "time_to_reach",
    "wrap_angle",
]
