"""The robot's Destination: what its skills command, and what motion control executes."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Destination"]


@dataclass(slots=True)
class Destination:
    """Target pose and ball-handling command of one robot (the seed's ``Destination``).

    Skills write it every frame they run; motion control reads it after the skills ran.
    ``kick_speed_mps`` is a one-shot: motion control fires it once and clears it.
    ``max_speed_mps`` (0 = the robot's limit) lets a skill approach gently.

    What the path to the pose keeps clear of (navigation, :mod:`workbench.runtime.navigation`):
    ``avoid_robots`` (every robot, ours and theirs; default on), ``avoid_ball`` (default off:
    most skills go to the ball) and ``avoid_defense_areas`` (default off). They hold for the
    frame they are written in: after navigation read them the runtime sets them back to these
    defaults (as it clears a kick), so a skill that opts out (a tackle, a screen, a dribble
    into contact) says so in every frame it runs, and a skill that stops saying it gets the
    defaults back. Every target is kept inside the field and its run-off whatever the flags.
    """

    x: float = 0.0
    y: float = 0.0
    rotation: float = 0.0
    dribble: bool = False
    kick_speed_mps: float = 0.0
    chip: bool = False
    max_speed_mps: float = 0.0
    # This frame's navigation flags (not recorded: the recorded Destination is the frame's end).
    avoid_robots: bool = field(default=True, metadata={"recorded": False})
    avoid_ball: bool = field(default=False, metadata={"recorded": False})
    avoid_defense_areas: bool = field(default=False, metadata={"recorded": False})

    def set_pose(self, x: float, y: float, rotation: float) -> None:
        self.x, self.y, self.rotation = x, y, rotation

    def kick(self, speed_mps: float, *, chip: bool = False) -> None:
        """Fire the kicker this frame (only works if the ball is in the mouth)."""
        self.kick_speed_mps, self.chip = speed_mps, chip

    def hold(self, x: float, y: float, rotation: float) -> None:
        """Stop where the robot is: no kick, no dribbler, full speed limit."""
        self.set_pose(x, y, rotation)
        self.dribble, self.kick_speed_mps, self.chip, self.max_speed_mps = False, 0.0, False, 0.0
