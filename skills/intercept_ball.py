"""Intercept ball: meet a moving ball on its path and take it into the mouth.

After the 2002 system's InterceptBall: below a ball speed threshold it runs move_to_ball; if
the ball flees it chases; otherwise it bisects the ball's path for the nearest point the robot
reaches ``lead_time_s`` before the ball (using the trajectory time estimate), and once it is
on the ball's line it receives: faces the ball with the dribbler on and gives with it.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_diff, angle_to, in_frame, param, time_to_reach


@dataclass(frozen=True)
class InterceptBallParams:
    slow_ball_speed_mps: float = param(doc="below this ball speed, just go and get it", min=0.05, max=2.0, step=0.05)
    slow_hysteresis_mps: float = param(doc="hysteresis on the slow-ball threshold", min=0.0, max=0.5, step=0.01)
    flee_angle_deg: float = param(
        doc="ball moving within this angle of robot-to-ball is fleeing: chase", min=0.0, max=90.0, step=1.0
    )
    lead_time_s: float = param(doc="be at the meeting point this long before the ball", min=0.0, max=1.5, step=0.02)
    lead_time_step_s: float = param(doc="lead time added after each missed intercept", min=0.0, max=0.5, step=0.01)
    max_lead_time_s: float = param(doc="lead time never grows past this", min=0.0, max=2.0, step=0.05)
    search_steps_count: int = param(doc="bisection steps along the ball's path", min=1, max=20, step=1)
    receive_radius_frac: float = param(
        doc="receive once this many robot radii off the ball's line", min=0.1, max=3.0, step=0.05
    )
    cushion_m: float = param(doc="gives back this far along the ball's path as it arrives", min=0.0, max=0.3, step=0.01)
    chase_lookahead_s: float = param(
        doc="chases where a fleeing ball will be this much later", min=0.0, max=1.0, step=0.05
    )
    miss_distance_m: float = param(doc="the ball this far past the robot is a miss", min=0.05, max=1.0, step=0.01)


class State(enum.Enum):
    GET_SLOW_BALL = "get slow ball"
    CHASE = "chase"
    INTERCEPT = "intercept"
    RECEIVE = "receive"


class InterceptBall(Skill):
    """Meet a rolling ball on its path and catch it in the mouth."""

    Params = InterceptBallParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target: tuple[float, float] | None = None
        self.lead_time_s: float | None = None  # adapted lead time; None = the param's
        self.misses = 0
        self.state = State.INTERCEPT
        self.meet_x = self.meet_y = 0.0
        self.off_line_m = 0.0
        self.missed = False

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: the point to face once the ball is still (default: their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def is_valid(self) -> bool:
        return self.frame.ball.seen or self.frame.ball.speed > 0

    def initialize(self) -> None:
        self.state = State.INTERCEPT
        self.missed = False
        self.approached = False

    def current_lead_time_s(self) -> float:
        return self.params.lead_time_s if self.lead_time_s is None else self.lead_time_s

    def execute(self) -> None:
        p, me, ball = self.params, self.me, self.frame.ball
        speed = ball.speed
        slow = p.slow_ball_speed_mps + (p.slow_hysteresis_mps if self.state is State.GET_SLOW_BALL else 0.0)
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        if speed < slow:
            self.state = State.GET_SLOW_BALL
            self.missed = False
            move_to_ball.configure(target=self.target)
            move_to_ball.run()
            return
        if self.state is State.GET_SLOW_BALL:
            self.state = State.INTERCEPT
        ux, uy = ball.vx / speed, ball.vy / speed
        to_ball = angle_to(me.x, me.y, ball.x, ball.y)
        heading = math.atan2(uy, ux)
        fleeing = abs(angle_diff(heading, to_ball)) < math.radians(p.flee_angle_deg)
        # Where the robot is along the ball's path, and how far off it.
        along, left = in_frame(me.x, me.y, ball.x, ball.y, ux, uy)
        off_line = abs(left)
        self.off_line_m = off_line
        self.missed = self.approached and along < -p.miss_distance_m and not self.has_ball()
        if along > 0:
            self.approached = True
        cmd = self.command
        cmd.max_speed_mps = 0.0
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        facing_ball = heading + math.pi
        if fleeing and along <= 0:
            self.state = State.CHASE
            cmd.dribble = False
            ahead = p.chase_lookahead_s
            tx, ty = ball.x + ball.vx * ahead, ball.y + ball.vy * ahead
            cmd.set_pose(tx - ux * contact, ty - uy * contact, heading)
            self.meet_x, self.meet_y = tx, ty
            return
        if along > 0 and off_line < p.receive_radius_frac * self.system.robot.radius_m:
            self.state = State.RECEIVE
            # On the line: stand with the mouth on it, facing the ball, and give as it arrives.
            gap = along - contact
            give = p.cushion_m if gap < 0.3 else 0.0
            px, py = ball.x + ux * (along + give), ball.y + uy * (along + give)
            cmd.set_pose(px, py, facing_ball)
            cmd.dribble = True
            self.meet_x, self.meet_y = px, py
            return
        self.state = State.INTERCEPT
        s = self._meeting_distance(ball.x, ball.y, ux, uy, speed)
        mx, my = ball.x + ux * s, ball.y + uy * s
        self.meet_x, self.meet_y = mx, my
        cmd.set_pose(mx + ux * contact, my + uy * contact, facing_ball)
        cmd.dribble = True
        self.debug.line(ball.x, ball.y, mx, my, "cyan")
        self.debug.circle(mx, my, 0.05, "cyan")

    def _meeting_distance(self, bx: float, by: float, ux: float, uy: float, speed: float) -> float:
        """Nearest distance along the ball's path the robot reaches lead time before the ball."""
        decel = self.system.ball.rolling_deceleration_mps2
        f = self.system.field
        s_stop = speed * speed / (2 * decel) if decel > 0 else 20.0
        # Keep the search inside the field: where the path meets a field line.
        limits = [s_stop]
        for u, b, half in ((ux, bx, f.half_length_m), (uy, by, f.half_width_m)):
            if abs(u) > 1e-9:
                limits.append(max((math.copysign(half, u) - b) / u, 0.0))
        s_max = min(limits)
        lead = self.current_lead_time_s()
        me, limits_robot = self.me, self.system.robot

        def slack(s: float) -> float:
            v2 = speed * speed - 2 * decel * s
            t_ball = (speed - math.sqrt(v2)) / decel if decel > 0 and v2 > 0 else (s / speed if decel <= 0 else s_stop)
            reach = s + limits_robot.front_distance_m  # the robot's front on the path at s
            t_robot = time_to_reach(me, bx + ux * reach, by + uy * reach, limits_robot)
            return t_ball - t_robot - lead

        if slack(s_max) < 0:
            return s_max
        lo, hi = 0.0, s_max
        for _ in range(self.params.search_steps_count):
            mid = (lo + hi) / 2
            if slack(mid) >= 0:
                hi = mid
            else:
                lo = mid
        return hi

    def evaluate(self) -> bool:
        """Frustrated while the ball is getting away past the robot (a missed intercept)."""
        return not self.missed

    def update(self) -> None:
        if self.last_evaluation is False and self.frustrated_for_s == 0.0:
            # Just missed: next time, be on the line earlier.
            self.misses += 1
            self.lead_time_s = min(
                self.current_lead_time_s() + self.params.lead_time_step_s, self.params.max_lead_time_s
            )

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball is in the mouth and (nearly) at rest relative to the robot."""
        if not self.has_ball(0.02 + tolerance):
            return False
        me, ball = self.me, self.frame.ball
        return math.hypot(ball.vx - me.vx, ball.vy - me.vy) < 0.5 + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "ball_speed_mps": self.frame.ball.speed,
            "lead_time_s": self.current_lead_time_s(),
            "misses": self.misses,
            "off_line_m": self.off_line_m,
            "meet_x_m": self.meet_x,
            "meet_y_m": self.meet_y,
        }
