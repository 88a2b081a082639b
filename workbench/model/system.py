"""System parameters: the field, the robots, the ball and the loop, from ``params/system.yaml``.

Every skill sees them as ``self.system`` (the seed's ``RoboCupParameters *params``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.config.params import ParamsError, Problem, build_params, node_mapping, param, read_yaml_mapping
from workbench.model.field import FieldGeometry

__all__ = ["BallConstants", "LoopConstants", "RobotConstants", "SystemParams", "load_system"]

SYSTEM_FILE = "system.yaml"


@dataclass(frozen=True, slots=True)
class RobotConstants:
    radius_m: float = param(doc="robot radius", min=0.05, max=0.09)
    height_m: float = param(doc="robot height", min=0.05, max=0.15)
    front_distance_m: float = param(doc="centre to the flat front (the mouth)", min=0.03, max=0.09)
    mass_kg: float = param(doc="robot mass", min=0.5, max=5.0)
    max_speed_mps: float = param(doc="top speed", min=0.1, max=6.0)
    max_acceleration_mps2: float = param(doc="top acceleration", min=0.1, max=10.0)
    max_angular_speed_radps: float = param(doc="top turn rate", min=0.1, max=30.0)
    max_angular_acceleration_radps2: float = param(doc="top turn acceleration", min=0.1, max=200.0)
    max_kick_speed_mps: float = param(doc="kick speed cap (rules: 6.5)", min=0.1, max=10.0)
    chip_angle_deg: float = param(doc="chip launch angle", min=10.0, max=80.0)
    dribbler_hold_force_n: float = param(doc="most force the dribbler holds the ball with", min=0.0, max=10.0)
    mouth_catch_distance_m: float = param(doc="ball this close to the mouth is in it", min=0.0, max=0.05)

    @property
    def mouth_half_width_m(self) -> float:
        """Half the width of the flat front, where it meets the circle."""
        return math.sqrt(max(self.radius_m**2 - self.front_distance_m**2, 0.0))


@dataclass(frozen=True, slots=True)
class BallConstants:
    radius_m: float = param(doc="ball radius", min=0.01, max=0.05)
    mass_kg: float = param(doc="ball mass", min=0.01, max=0.2)
    sliding_deceleration_mps2: float = param(doc="deceleration while sliding", min=0.0, max=20.0)
    rolling_deceleration_mps2: float = param(doc="deceleration while rolling", min=0.0, max=5.0)
    wall_restitution: float = param(doc="bounce off walls and posts", min=0.0, max=1.0)
    robot_restitution: float = param(doc="bounce off robots", min=0.0, max=1.0)
    bounce_restitution: float = param(doc="vertical bounce on landing", min=0.0, max=1.0)


@dataclass(frozen=True, slots=True)
class LoopConstants:
    vision_rate_hz: float = param(doc="vision frames (and skill runs) a second", min=10.0, max=400.0)
    physics_substeps: int = param(doc="physics steps a frame (at least: a fast ball gets more)", min=1, max=50)
    max_ball_travel_m: float = param(
        doc="a fast ball's frame gets more physics steps, so that it moves at most this far in one", min=0.001, max=1.0
    )
    solver_iterations: int = param(doc="contact and joint solver iterations a physics step", min=1, max=50)

    @property
    def frame_dt_s(self) -> float:
        return 1.0 / self.vision_rate_hz


@dataclass(frozen=True, slots=True)
class SystemParams:
    """Everything a skill may assume about the world it plays in."""

    division: str
    field: FieldGeometry
    robot: RobotConstants
    ball: BallConstants
    loop: LoopConstants
    divisions: tuple[str, ...] = ("A", "B")


def load_system(path: Path, *, division: str | None = None) -> SystemParams:
    """Read the system params file; ``division`` (a play's or the command line's) overrides."""
    name = str(path)
    top = read_yaml_mapping(path)
    problems: list[Problem] = []
    sections: dict[str, Any] = {}
    for key in ("division", "divisions", "robot", "ball", "loop"):
        if key not in top:
            problems.append(Problem(name, "missing key", key=key))
    for key, (_, node) in top.items():
        if key not in ("division", "divisions", "robot", "ball", "loop"):
            problems.append(Problem(name, "unknown key", key=key, line=node.start_mark.line + 1))
    if problems:
        raise ParamsError(problems)

    def section(cls: type, key: str, node: Any) -> Any:
        try:
            return build_params(cls, node_mapping(node, file=name, key=key), file=name, prefix=key + ".")
        except ParamsError as exc:
            problems.extend(exc.problems)
            return None

    geometries: dict[str, FieldGeometry] = {}
    for div, (_, node) in node_mapping(top["divisions"][1], file=name, key="divisions").items():
        geometries[div] = section(FieldGeometry, f"divisions.{div}", node)
    for key, cls in (("robot", RobotConstants), ("ball", BallConstants), ("loop", LoopConstants)):
        sections[key] = section(cls, key, top[key][1])
    chosen = division or top["division"][0]
    if chosen not in geometries:
        line = top["division"][1].start_mark.line + 1 if division is None else None
        problems.append(
            Problem(name, f"division {chosen!r} is not one of {sorted(geometries)}", key="division", line=line)
        )
    if problems:
        raise ParamsError(problems)
    return SystemParams(
        division=str(chosen),
        field=geometries[chosen],
        divisions=tuple(sorted(geometries)),
        **sections,
    )
