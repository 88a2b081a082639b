"""``workbench new-skill NAME``: a skill, its params file and its play, from templates."""

from __future__ import annotations

from pathlib import Path

from workbench.workspace import Workspace

__all__ = ["write_new_skill"]

SKILL = '''"""{title}: one line saying what this skill makes the robot do."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, param


@dataclass(frozen=True)
class {cls}Params:
    """Loaded from params/{name}.yaml; every field needs a value there (no silent defaults)."""

    approach_speed_mps: float = param(doc="top speed on the way to the ball", min=0.1, max=3.0, step=0.1)
    arrive_distance_m: float = param(doc="counts as arrived this close to the ball", min=0.09, max=0.5, step=0.01)
    patience_s: float = param(doc="frustrated after this long without getting closer", min=0.1, max=10.0, step=0.1)


class State(enum.Enum):
    APPROACH = "approach"
    ARRIVED = "arrived"


class {cls}(Skill):
    """Drive to the ball and stop in front of it (replace with what your skill does)."""

    Params = {cls}Params

    def configure(self, **args: object) -> None:
        """Arguments from the play's ``args:`` (or from a skill that runs this one). Check
        and store them here; reject what you do not understand."""
        super().configure(**args)

    def is_valid(self) -> bool:
        """Can the skill do its job now? Called by whoever considers running it."""
        return True

    def initialize(self) -> None:
        """Once, when the skill (re)starts; ``self.timer`` was just reset. Reset state here."""
        self.state = State.APPROACH
        self.distance_m = math.inf
        self.best_distance_m = math.inf
        self.best_time_s = 0.0

    def execute(self) -> None:
        """Every frame it runs: read ``self.frame`` (vision), write ``self.command``."""
        me, ball = self.me, self.frame.ball
        self.distance_m = math.hypot(ball.x - me.x, ball.y - me.y)
        facing = math.atan2(ball.y - me.y, ball.x - me.x)
        stand_off = self.params.arrive_distance_m * 0.8
        self.command.set_pose(ball.x - math.cos(facing) * stand_off, ball.y - math.sin(facing) * stand_off, facing)
        self.command.max_speed_mps = self.params.approach_speed_mps
        self.state = State.ARRIVED if self.is_finished() else State.APPROACH
        self.debug.line(me.x, me.y, ball.x, ball.y, "yellow")

    def evaluate(self) -> bool:
        """After each frame it ran: True if making progress, False if frustrated."""
        if self.distance_m < self.best_distance_m - 0.01:
            self.best_distance_m, self.best_time_s = self.distance_m, self.timer.elapsed_s()
        return self.is_finished() or self.timer.elapsed_s() - self.best_time_s < self.params.patience_s

    def update(self) -> None:
        """After ``evaluate``: adapt to what frustrates the skill (here: start over)."""
        if self.last_evaluation is False:
            self.best_distance_m, self.best_time_s = math.inf, self.timer.elapsed_s()

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Done, within ``tolerance`` metres."""
        return self.distance_m <= self.params.arrive_distance_m + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        """Shown in the browser's live panel and plots."""
        return {{"distance_m": self.distance_m}}
'''

PARAMS = """# Parameters of the {name} skill (types and bounds: {cls}Params in skills/{name}.py).
# Edit while the workbench runs: the skill picks up a saved change in the next frame.

approach_speed_mps: 1.5   # top speed on the way; lower it if the robot overshoots the ball
arrive_distance_m: 0.15   # arrived this close (centre to ball); raise it to finish earlier
patience_s: 1.0           # frustrated after this long without progress; raise it for slow approaches
"""

PLAY = """# Skill play for {name}: one robot, a ball somewhere in front of it.
description: {title} reaches a ball placed at random
skill: {name}
timeout_s: 6
ball:
  position: [[0.5, 2.0], [-1.5, 1.5]]   # [lo, hi] ranges are drawn from the run's seed
ours:
  - id: 0
    position: [-1.0, 0.0]
    heading_deg: 0
    skill: {name}
validations:
  - eventually: robot_near_ball
    robot: 0
    distance_m: 0.2
  - always: robot_in_field
    robot: 0
"""


def write_new_skill(ws: Workspace, name: str) -> list[Path]:
    """Write the three files; FileExistsError (naming the file) if any exists already."""
    cls = "".join(part.capitalize() for part in name.split("_"))
    title = name.replace("_", " ").capitalize()
    files = {
        ws.skills_dir / f"{name}.py": SKILL,
        ws.params_dir / f"{name}.yaml": PARAMS,
        ws.plays_dir / f"{name}.yaml": PLAY,
    }
    for path in files:
        if path.exists():
            raise FileExistsError(0, "exists", str(path))
    for path, template in files.items():
        path.write_text(template.format(name=name, cls=cls, title=title), encoding="utf-8")
    return list(files)
