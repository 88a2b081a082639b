"""Plain state types shared by the simulator, vision and the skill runtime.

The simulator owns the true world; it hands out these snapshots. Skills never see them: they
see :class:`workbench.runtime.vision.VisionFrame`.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

__all__ = ["BallState", "RobotCommand", "RobotKey", "RobotState", "Team"]


class Team(enum.Enum):
    """Ours is blue and attacks +x; theirs is yellow and defends the goal at +x."""

    OURS = "ours"
    THEIRS = "theirs"

    # Robot keys (team, id) are hashed several times a robot a frame; Enum's own __hash__ is
    # Python code. Members are singletons, so identity hashing is equivalent (and dicts keep
    # insertion order, so nothing depends on the hash values).
    __hash__ = object.__hash__


RobotKey = tuple[Team, int]


@dataclass(slots=True)
class BallState:
    """The true ball: position (z is height above the carpet) and velocity."""

    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    vx: float = 0.0
    vy: float = 0.0
    vz: float = 0.0


@dataclass(slots=True)
class RobotState:
    """A true robot pose and velocity (global frame)."""

    team: Team
    robot_id: int
    x: float
    y: float
    heading: float
    vx: float = 0.0
    vy: float = 0.0
    omega: float = 0.0


@dataclass(slots=True)
class RobotCommand:
    """What motion control sends a robot each frame: what its firmware turns into wheel speeds.

    Velocities are in the robot's own frame (forward along the heading, left across it).
    ``kick_speed_mps`` > 0 fires the kicker this frame if the ball is in the mouth.
    """

    forward_mps: float = 0.0
    left_mps: float = 0.0
    angular_radps: float = 0.0
    dribble: bool = False
    kick_speed_mps: float = 0.0
    chip: bool = False
