"""The robot's Destination: what its skills command, and what motion control executes."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Destination"]


@dataclass(slots=True)
class Destination:
    """Target pose and ball-handling command of one robot (the seed's ``Destination``).

    Skills write it every frame they run; motion control reads it after the skills ran.
    ``kick_speed_mps`` is a one-shot: motion control fires it once and clears it.
    ``max_speed_mps`` (0 = the robot's limit) lets a skill approach gently.
    """

    x: float = 0.0
    y: float = 0.0
    rotation: float = 0.0
    dribble: bool = False
    kick_speed_mps: float = 0.0
    chip: bool = False
    max_speed_mps: float = 0.0

    def set_pose(self, x: float, y: float, rotation: float) -> None:
        self.x, self.y, self.rotation = x, y, rotation

    def kick(self, speed_mps: float, *, chip: bool = False) -> None:
        """Fire the kicker this frame (only works if the ball is in the mouth)."""
        self.kick_speed_mps, self.chip = speed_mps, chip

    def hold(self, x: float, y: float, rotation: float) -> None:
        """Stop where the robot is: no kick, no dribbler, full speed limit."""
        self.set_pose(x, y, rotation)
        self.dribble, self.kick_speed_mps, self.chip, self.max_speed_mps = False, 0.0, False, 0.0
