"""Simple kick: take the ball and kick it into the widest opening of their goal."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, param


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
    AIM = "aim"
    KICKED = "kicked"


# Bound once: reading an Enum member from its class is a slow lookup in Python 3.11.
GET_BALL, AIM, KICKED = State.GET_BALL, State.AIM, State.KICKED


class SimpleKick(Skill):
    """Get behind the ball facing the widest gap in their goal, then kick."""

    Params = SimpleKickParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = GET_BALL
        self.aim_tolerance_deg: float | None = None  # adapted; None = the param's
        self.aim_x, self.aim_y = self.system.field.their_goal
        self.opening_deg = 0.0
        self._goal_x_m = self.system.field.half_length_m
        self._touch_m = self.system.robot.radius_m + self.system.ball.radius_m

    def initialize(self) -> None:
        self.state = GET_BALL
        self.holding_since_s: float | None = None
        self.kicks = 0
        self.kicked_at_s = 0.0

    def tolerance_deg(self) -> float:
        return self.params.aim_tolerance_deg if self.aim_tolerance_deg is None else self.aim_tolerance_deg

    def widest_opening(self, bx: float, by: float) -> tuple[float, float]:
        """(aim angle, opening width) in radians, of the widest gap seen from the ball."""
        p, frame = self.params, self.frame
        gx = self._goal_x_m
        half = self.system.field.goal_width_m / 2 - p.post_margin_m
        atan2, asin, hypot = math.atan2, math.asin, math.hypot
        ax, ay_lo, ay_hi = gx - bx, -half - by, half - by  # from the ball to the posts
        lo, hi = atan2(ay_lo, ax), atan2(ay_hi, ax)
        blocked = []
        reach = self._touch_m + p.shadow_margin_m
        my_id = self.robot_id
        for team, mine in ((frame.theirs, False), (frame.ours, True)):
            for r in team.values():
                x = r.x
                if x <= bx or (mine and r.robot_id == my_id):
                    continue
                dx, dy = x - bx, r.y - by
                d = hypot(dx, dy)
                centre = atan2(dy, dx)
                ratio = reach / d
                width = asin(ratio if ratio < 1.0 else 1.0)
                blocked.append((centre - width, centre + width))
        # The gaps between the shadows (widest first found wins a tie, as max() would).
        best = None
        best_width = 0.0
        start = lo
        blocked.sort()
        for b_lo, b_hi in blocked:
            if b_lo > start:
                end = hi if hi < b_lo else b_lo
                if end > start and (best is None or end - start > best_width):
                    best, best_width = (start, end), end - start
            start = b_hi if b_hi > start else start
        if start < hi and (best is None or hi - start > best_width):
            best = (start, hi)
        if best is None:
            return (lo + hi) / 2, 0.0
        a, b = best
        # A gap between a post and a robot's shadow: aim toward the post, away from the robot.
        frac = p.post_side_frac
        if a == lo and b != hi:
            frac = 1.0 - frac
        elif a == lo and b == hi:
            frac = 0.5
        return a + (b - a) * frac, b - a

    def execute(self) -> None:
        p, ball, me = self.params, self.frame.ball, self.me
        if self.state is KICKED:
            if ball.speed > 0.5 or self.frame.time_s - self.kicked_at_s < 0.2:
                self.command.set_pose(me.x, me.y, me.heading)
                self.command.dribble = False
                return
            self.state = GET_BALL  # the kick did not take: go again
        bx, by = ball.x, ball.y
        angle, opening = self.widest_opening(bx, by)
        self.opening_deg = math.degrees(opening)
        gx = self._goal_x_m
        aim_y = by + (gx - bx) * math.tan(angle)
        self.aim_x, self.aim_y = gx, aim_y
        self.debug.line(bx, by, gx, aim_y, "red")
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        move_to_ball.configure(target=(gx, aim_y))
        move_to_ball.run()
        if not self.has_ball(0.03):
            self.state, self.holding_since_s = GET_BALL, None
            return
        self.state = AIM
        if self.holding_since_s is None:
            self.holding_since_s = self.frame.time_s
        self.command.dribble = True
        heading_to_aim = math.atan2(self.aim_y - me.y, self.aim_x - me.x)
        error = abs(math.remainder(heading_to_aim - me.heading, math.tau))
        if error <= math.radians(self.tolerance_deg()) and self.has_ball():
            self.command.kick(p.kick_speed_mps)
            self.command.dribble = False
            self.kicks += 1
            self.kicked_at_s = self.frame.time_s
            self.state = KICKED

    def evaluate(self) -> bool:
        """Frustrated when holding the ball too long without a shot it dares to take."""
        if self.state is not AIM or self.holding_since_s is None:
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
        return self.state is KICKED and ball.vx > 0.5 - tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "opening_deg": self.opening_deg,
            "aim_y_m": self.aim_y,
            "aim_tolerance_deg": self.tolerance_deg(),
            "kicks": getattr(self, "kicks", 0),
        }
