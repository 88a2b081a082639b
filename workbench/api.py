"""The public names skills and plays' code may use: import from here, nothing deeper.

from workbench.api import Skill, param, time_to_reach
"""

from workbench.destination import Destination
from workbench.field import FieldGeometry
from workbench.geometry import angle_diff, angle_to, distance, point_segment_distance, wrap_angle
from workbench.motion import time_to_distance, time_to_reach
from workbench.params import param
from workbench.skill import DebugDraw, Skill, Strategy, VisionTimer
from workbench.skill_set import SkillSet
from workbench.system import BallConstants, RobotConstants, SystemParams
from workbench.vision import BallObservation, RobotObservation, VisionFrame
from workbench.world import Team

__all__ = [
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
    "distance",
    "param",
    "point_segment_distance",
    "time_to_distance",
    "time_to_reach",
    "wrap_angle",
]
