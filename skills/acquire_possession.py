"""Acquire possession: get the ball however it lies (the 2002 playbook's aggressor skill).

A composite of this robot's SkillSet, after the 2002 AcquirePossession: a ball against a wall
is pulled off it (pull_ball_off_wall, when the SkillSet has it), an opponent holding the ball
is stripped (strip_ball), a fast ball is intercepted (intercept_ball), a free slow one
approached (move_to_ball). It picks one every frame, uninitializes the ones it leaves, and
is finished when the ball is in our mouth. Frustrated when the lower-level skill it runs stays
frustrated, or one way of getting the ball takes too long; ``update`` then forces the other way
(intercept instead of approach and back; a fresh strip) for a while.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, clamp_point, param, point_at


@dataclass(frozen=True)
class AcquirePossessionParams:
    fast_ball_speed_mps: float = param(
        doc="a ball faster than this is intercepted, a slower one approached", min=0.05, max=3.0, step=0.05
    )
    fast_hysteresis_mps: float = param(doc="hysteresis on the fast-ball threshold", min=0.0, max=1.0, step=0.01)
    threshold_step_mps: float = param(
        doc="the fast-ball threshold drops this much after a frustrated approach", min=0.0, max=1.0, step=0.01
    )
    min_fast_ball_speed_mps: float = param(
        doc="the adapted fast-ball threshold stays above this", min=0.05, max=3.0, step=0.05
    )
    sub_patience_s: float = param(
        doc="frustrated once the running lower-level skill is frustrated this long", min=0.0, max=5.0, step=0.05
    )
    mode_timeout_s: float = param(
        doc="frustrated after this long in one mode without the ball", min=0.5, max=20.0, step=0.1
    )
    field_margin_m: float = param(
        doc="never drives further than this beyond the field lines", min=-0.2, max=0.3, step=0.01
    )
    switch_hold_s: float = param(
        doc="after a frustration the other mode is forced this long", min=0.0, max=5.0, step=0.1
    )


class State(enum.Enum):
    APPROACH = "approach"  # move_to_ball
    INTERCEPT = "intercept"  # intercept_ball
    STRIP = "strip"  # strip_ball
    OFF_WALL = "off wall"  # pull_ball_off_wall (which hands a ball in a corner to pull_ball_off_corner)
    HAVE_BALL = "have ball"


SUB_SKILL = {
    State.APPROACH: "move_to_ball",
    State.INTERCEPT: "intercept_ball",
    State.STRIP: "strip_ball",
    State.OFF_WALL: "pull_ball_off_wall",
}
WALL_SKILLS = ("pull_ball_off_wall", "pull_ball_off_corner")


class AcquirePossession(Skill):
    """Approach, intercept or strip: whichever the ball's situation calls for."""

    Params = AcquirePossessionParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target: tuple[float, float] | None = None
        self.state = State.APPROACH
        self.switches = 0
        self.forced: State | None = None
        self.forced_until_s = -math.inf
        self.sub_frustrated_s = 0.0
        self.mode_since_s = 0.0
        self.fast_ball_speed_mps: float | None = None  # adapted; None = the param's

    def fast_threshold(self) -> float:
        return self.params.fast_ball_speed_mps if self.fast_ball_speed_mps is None else self.fast_ball_speed_mps

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: the point to face with the ball (default: their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def is_valid(self) -> bool:
        return self.frame.ball.seen or self.frame.ball.speed > 0

    def initialize(self) -> None:
        self.state = State.APPROACH
        self.mode_since_s = self.frame.time_s
        self.forced, self.forced_until_s = None, -math.inf
        self.sub_frustrated_s = 0.0

    def on_wall(self) -> bool:
        """The ball lies against a wall (when this SkillSet has the wall skills at all)."""
        skills = self.skill_set.skills
        return all(name in skills for name in WALL_SKILLS) and skills["pull_ball_off_wall"].is_valid()

    def choose(self) -> State:
        """The mode the situation calls for (before any forced switch), in the 2002 order:
        off the wall, strip, then intercept or approach."""
        p, ball = self.params, self.frame.ball
        if self.on_wall():
            return State.OFF_WALL
        if self.skill_set.get_skill("strip_ball").is_valid():
            return State.STRIP
        fast = self.fast_threshold() - (p.fast_hysteresis_mps if self.state is State.INTERCEPT else 0.0)
        return State.INTERCEPT if ball.speed >= fast else State.APPROACH

    def execute(self) -> None:
        now = self.frame.time_s
        # Holding the ball is not the end while still stripping it or pulling it off the wall.
        busy = self.skill_set.get_skill("strip_ball").is_valid() or self.on_wall()
        if self.has_ball(0.02) and not busy:
            # Ours: no lower-level skill runs now (the framework uninitializes them); keep the ball.
            # Settle the ball into the mouth: creep onto it, dribbler on.
            me, ball, cmd = self.me, self.frame.ball, self.command
            contact = self.system.robot.front_distance_m + self.system.ball.radius_m - 0.005
            cmd.set_pose(*point_at(ball.x, ball.y, me.heading, -contact), me.heading)
            cmd.dribble, cmd.max_speed_mps = True, 0.3
            self.state = State.HAVE_BALL
            return
        mode = self.choose()
        if self.forced is not None and now < self.forced_until_s and mode in (State.APPROACH, State.INTERCEPT):
            mode = self.forced
        if mode is not self.state:
            self.mode_since_s = now
        self.state = mode
        skill = self.skill_set.get_skill(SUB_SKILL[mode])
        if mode in (State.APPROACH, State.INTERCEPT):
            skill.configure(target=self.target)
        skill.run()
        self.sub_frustrated_s = skill.frustrated_for_s
        if mode is State.OFF_WALL:
            return  # that one has to go beyond the field lines
        f, cmd, margin = self.system.field, self.command, self.params.field_margin_m
        if mode is State.APPROACH and not f.in_field(self.frame.ball.x, self.frame.ball.y):
            return  # a slow ball lying in the run-off: fetch it (navigation lets us that far)
        # Whatever the lower-level skill wants, do not chase the ball off the field.
        cmd.x, cmd.y = clamp_point(cmd.x, cmd.y, f.half_length_m + margin, f.half_width_m + margin)

    def evaluate(self) -> bool:
        """Frustrated: the lower-level skill stays frustrated, or this mode takes too long."""
        if self.state is State.HAVE_BALL:
            return True
        p = self.params
        if self.sub_frustrated_s > p.sub_patience_s:
            return False
        return self.frame.time_s - self.mode_since_s < p.mode_timeout_s

    def update(self) -> None:
        if self.last_evaluation is not False or self.frustrated_for_s > 0.0:
            return
        # This way is not working: try the other one for a while (a fresh strip if stripping).
        p, now = self.params, self.frame.time_s
        self.switches += 1
        if self.state in (State.STRIP, State.OFF_WALL):
            # No other way for these: start the same one afresh (its own update adapts it).
            self.skill_set.get_skill(SUB_SKILL[self.state]).uninitialize()
            self.forced = None
        else:
            if self.state is State.APPROACH:
                # The ball keeps getting away from the approach: treat slower balls as moving.
                self.fast_ball_speed_mps = max(self.fast_threshold() - p.threshold_step_mps, p.min_fast_ball_speed_mps)
                self.forced = State.INTERCEPT
            else:
                # Intercepting does not work: go straight for it, and intercept a little less readily.
                self.fast_ball_speed_mps = min(self.fast_threshold() + p.threshold_step_mps, p.fast_ball_speed_mps)
                self.forced = State.APPROACH
            self.forced_until_s = now + p.switch_hold_s
            self.skill_set.get_skill(SUB_SKILL[self.state]).uninitialize()
        self.mode_since_s = now

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball is in our mouth and no opponent holds it."""
        return self.has_ball(0.02 + tolerance) and not (
            self.skill_set.get_skill("strip_ball").is_valid() or self.on_wall()
        )

    def exposed_values(self) -> dict[str, float | str | bool]:
        forced = self.forced.value if self.forced is not None and self.frame.time_s < self.forced_until_s else "-"
        return {
            "ball_speed_mps": self.frame.ball.speed,
            "fast_ball_speed_mps": self.fast_threshold(),
            "switches": self.switches,
            "forced_mode": forced,
            "sub_frustrated_s": self.sub_frustrated_s,
        }
