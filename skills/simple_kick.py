"""Simple kick: take the ball and kick it into the widest opening of their goal.

It gets the ball with move_to_ball. A ball against a wall or in a corner cannot be got behind:
it hands that one to pull_ball_off_wall (which hands a corner ball on to pull_ball_off_corner)
until the ball is back in the field on the dribbler, then shoots from there.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_diff, angle_to, param


@dataclass(frozen=True)
class SimpleKickParams:
    kick_speed_mps: float = param(doc="kick speed (the rules cap it at 6.5)", min=0.5, max=6.5, step=0.1)
    post_margin_m: float = param(doc="aims at least this far inside the posts", min=0.0, max=0.3, step=0.01)
    post_side_frac: float = param(
        doc="where in the gap to aim: 0.5 its middle, 1 the post side (away from a goalie)", min=0.0, max=1.0, step=0.05
    )
    shadow_margin_m: float = param(
        doc="widens each opponent's shadow on the goal by this", min=0.0, max=0.2, step=0.005
    )
    aim_tolerance_deg: float = param(doc="kicks when the heading is this close to the aim", min=0.2, max=15.0, step=0.1)
    aim_tolerance_step_deg: float = param(
        doc="tolerance added each time aiming is frustrated", min=0.0, max=5.0, step=0.1
    )
    max_aim_tolerance_deg: float = param(doc="tolerance never grows past this", min=0.2, max=20.0, step=0.1)
    align_timeout_s: float = param(
        doc="frustrated after holding the ball this long without a shot", min=0.1, max=5.0, step=0.05
    )


class State(enum.Enum):
    GET_BALL = "get ball"
    OFF_WALL = "off the wall"  # pull_ball_off_wall brings a wall or corner ball back into the field
    AIM = "aim"
    KICKED = "kicked"


class SimpleKick(Skill):
    """Get behind the ball facing the widest gap in their goal, then kick."""

    Params = SimpleKickParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = State.GET_BALL
        self.aim_tolerance_deg: float | None = None  # adapted; None = the param's
        self.aim_x, self.aim_y = self.system.field.their_goal
        self.opening_deg = 0.0
        self.kicks = 0

    def initialize(self) -> None:
        self.state = State.GET_BALL
        self.holding_since_s: float | None = None
        self.kicks = 0
        self.kicked_at_s = 0.0

    def tolerance_deg(self) -> float:
        return self.params.aim_tolerance_deg if self.aim_tolerance_deg is None else self.aim_tolerance_deg

    def widest_opening(self, bx: float, by: float) -> tuple[float, float]:
        """(aim angle, opening width) in radians, of the widest gap seen from the ball."""
        f, p = self.system.field, self.params
        gx = f.half_length_m
        half = f.goal_width_m / 2 - p.post_margin_m
        lo, hi = angle_to(bx, by, gx, -half), angle_to(bx, by, gx, half)
        # Each robot in front of the ball shadows the angle its body (grown by the ball) covers.
        reach = self.system.robot.radius_m + self.system.ball.radius_m + p.shadow_margin_m
        me = self.me
        blocked = []
        for r in [*self.frame.theirs.values(), *self.frame.ours.values()]:
            if r is me or r.x <= bx:
                continue
            dx, dy = r.x - bx, r.y - by
            centre = math.atan2(dy, dx)
            width = math.asin(min(1.0, reach / math.hypot(dx, dy)))
            blocked.append((centre - width, centre + width))
        # The gaps between the shadows, from post to post.
        gaps = []
        start = lo
        for b_lo, b_hi in sorted(blocked):
            if b_lo > start:
                gaps.append((start, min(b_lo, hi)))
            start = max(start, b_hi)
        if start < hi:
            gaps.append((start, hi))
        gaps = [(a, b) for a, b in gaps if b > a]
        if not gaps:
            return (lo + hi) / 2, 0.0
        a, b = max(gaps, key=lambda g: g[1] - g[0])
        # A gap between a post and a robot's shadow: aim toward the post, away from the robot.
        frac = p.post_side_frac
        if a == lo and b != hi:
            frac = 1.0 - frac
        elif a == lo and b == hi:
            frac = 0.5
        return a + (b - a) * frac, b - a

    def kick_heading(self, speed_mps: float) -> float:
        """Where a kick now would send the ball: the kicker adds the robot's own velocity, so a
        robot still sliding sideways sends it off its heading."""
        me = self.me
        return math.atan2(me.vy + speed_mps * math.sin(me.heading), me.vx + speed_mps * math.cos(me.heading))

    def execute(self) -> None:
        p, ball, me = self.params, self.frame.ball, self.me
        if self.state is State.KICKED:
            if ball.speed > 0.5 or self.frame.time_s - self.kicked_at_s < 0.2:
                self.command.set_pose(me.x, me.y, me.heading)
                self.command.dribble = False
                return
            self.state = State.GET_BALL  # the kick did not take: go again
        off_wall = self.skill_set.get_skill("pull_ball_off_wall")
        if self.state is State.GET_BALL and not self.has_ball(0.03) and off_wall.is_valid():
            self.state = State.OFF_WALL
        if self.state is State.OFF_WALL:
            if off_wall.is_valid() and not off_wall.is_finished():
                off_wall.run()
                return
            self.state = State.GET_BALL
        angle, opening = self.widest_opening(ball.x, ball.y)
        self.opening_deg = math.degrees(opening)
        gx = self.system.field.half_length_m
        self.aim_x, self.aim_y = gx, ball.y + (gx - ball.x) * math.tan(angle)
        self.debug.line(ball.x, ball.y, self.aim_x, self.aim_y, "red")
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        move_to_ball.configure(target=(self.aim_x, self.aim_y))
        move_to_ball.run()
        if not self.has_ball(0.03):
            self.state, self.holding_since_s = State.GET_BALL, None
            return
        self.state = State.AIM
        if self.holding_since_s is None:
            self.holding_since_s = self.frame.time_s
        self.command.dribble = True
        error = abs(angle_diff(angle_to(me.x, me.y, self.aim_x, self.aim_y), self.kick_heading(p.kick_speed_mps)))
        if error <= math.radians(self.tolerance_deg()) and self.has_ball():
            self.command.kick(p.kick_speed_mps)
            self.command.dribble = False
            self.kicks += 1
            self.kicked_at_s = self.frame.time_s
            self.state = State.KICKED

    def evaluate(self) -> bool:
        """Frustrated when holding the ball too long without a shot it dares to take."""
        if self.state is not State.AIM or self.holding_since_s is None:
            return True
        return self.frame.time_s - self.holding_since_s < self.params.align_timeout_s

    def update(self) -> None:
        if self.last_evaluation is False:
            # Can't line up that precisely: accept a rougher shot, and measure from now.
            p = self.params
            self.aim_tolerance_deg = min(self.tolerance_deg() + p.aim_tolerance_step_deg, p.max_aim_tolerance_deg)
            self.holding_since_s = self.frame.time_s

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Kicked, and the ball is on its way toward their goal."""
        ball = self.frame.ball
        return self.state is State.KICKED and ball.vx > 0.5 - tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "opening_deg": self.opening_deg,
            "aim_y_m": self.aim_y,
            "aim_tolerance_deg": self.tolerance_deg(),
            "kicks": self.kicks,
        }
