"""Intercept ball: meet a moving ball on its path and take it into the mouth.

After the 2002 system's InterceptBall: below a ball speed threshold it runs move_to_ball; if
the ball flees it chases; otherwise it looks along the ball's path for the nearest point the
robot reaches, at rest, ``lead_time_s`` before the ball (the trajectory estimate with braking,
``time_to_reach(..., final_speed_mps=...)``), and once it is on the ball's line it receives:
faces the ball with the dribbler on and gives with it.

The meeting point holds from frame to frame: last frame's point is kept while the robot can
still make it (``keep_slack_s``), so it does not jump between a near point and the far end of
the path; the robot arrives standing, not sliding across the line; and it stays receiving
until it is ``receive_exit_frac`` robot radii off the line, not at the first centimetre of
drift. Every point it aims at is inside the field lines: a ball that leaves is not followed.
A ball that comes to rest against a wall is not its job (``is_valid`` false): it waits beside it.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_diff, angle_to, clamp_point, in_frame, param, time_to_reach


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
    path_samples_count: int = param(
        doc="points tried along the ball's path before the bisection", min=2, max=60, step=1
    )
    arrive_speed_mps: float = param(doc="reach the meeting point no faster than this", min=0.0, max=3.0, step=0.05)
    keep_slack_s: float = param(
        doc="keep last frame's meeting point while the robot is at most this late for it", min=0.0, max=1.0, step=0.01
    )
    late_frames_count: int = param(
        doc="look for a new meeting point after this many frames running too late", min=1, max=30, step=1
    )
    receive_radius_frac: float = param(
        doc="receive once this many robot radii off the ball's line", min=0.1, max=3.0, step=0.05
    )
    receive_exit_frac: float = param(
        doc="stop receiving only beyond this many robot radii off the ball's line", min=0.1, max=6.0, step=0.05
    )
    field_margin_m: float = param(
        doc="meeting and chase points stay this far inside the field lines", min=-0.2, max=1.0, step=0.01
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
        self.meeting: tuple[float, float] | None = None  # last frame's meeting point on the path
        self.late_frames = 0  # frames in a row the robot was too late for the meeting point
        self.receive_s = (0.0, 0.0)  # where on the ball's line the robot's centre stands to receive

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: the point to face once the ball is still (default: their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def is_valid(self) -> bool:
        """A ball to meet (seen, or still moving on its track), but not a slow ball against a wall
        or in a corner: nothing gets behind that one to collect it (pull_ball_off_wall's job)."""
        ball = self.frame.ball
        if not (ball.seen or ball.speed > 0):
            return False
        aim = self.target if self.target is not None else self.system.field.their_goal
        slow = ball.speed < self.params.slow_ball_speed_mps
        return not slow or self.skill_set.get_skill("move_to_ball").fits_behind_ball(*aim)

    def initialize(self) -> None:
        self.state = State.INTERCEPT
        self.missed = False
        self.approached = False
        self.meeting = None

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
            self.meeting = None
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
        f = self.system.field
        if fleeing and along <= 0:
            self.state = State.CHASE
            self.meeting = None
            cmd.dribble = False
            ahead = p.chase_lookahead_s
            tx, ty = ball.x + ball.vx * ahead, ball.y + ball.vy * ahead
            tx, ty = clamp_point(tx, ty, f.half_length_m - p.field_margin_m, f.half_width_m - p.field_margin_m)
            cmd.set_pose(tx - ux * contact, ty - uy * contact, heading)
            self.meet_x, self.meet_y = tx, ty
            return
        band = p.receive_exit_frac if self.state is State.RECEIVE else p.receive_radius_frac
        if along > 0 and off_line < band * self.system.robot.radius_m:
            if self.state is not State.RECEIVE:
                # Where on the line to stand: here, fixed, so the robot brakes to it instead of
                # sliding along the path with its own projection.
                self.receive_s = (ball.x + ux * along, ball.y + uy * along)
            self.state = State.RECEIVE
            self.meeting = None
            stand = max(in_frame(self.receive_s[0], self.receive_s[1], ball.x, ball.y, ux, uy)[0], contact)
            # On the line: stand with the mouth on it, facing the ball, and give as it arrives.
            gap = stand - contact
            give = p.cushion_m if gap < 0.3 else 0.0
            px, py = ball.x + ux * (stand + give), ball.y + uy * (stand + give)
            cmd.set_pose(px, py, facing_ball)
            cmd.dribble = True
            self.meet_x, self.meet_y = px, py
            return
        self.state = State.INTERCEPT
        s = self._meeting_distance(ball.x, ball.y, ux, uy, speed)
        mx, my = ball.x + ux * s, ball.y + uy * s
        self.meet_x, self.meet_y = mx, my
        self.meeting = (mx, my)
        cmd.set_pose(mx + ux * contact, my + uy * contact, facing_ball)
        cmd.dribble = True
        self.debug.line(ball.x, ball.y, mx, my, "cyan")
        self.debug.circle(mx, my, 0.05, "cyan")

    def _meeting_distance(self, bx: float, by: float, ux: float, uy: float, speed: float) -> float:
        """Distance along the ball's path of the nearest point the robot reaches, arriving no
        faster than ``arrive_speed_mps``, lead time before the ball; last frame's point while the
        robot is still (nearly) in time for it; the point it is least late for if there is none."""
        p = self.params
        decel = self.system.ball.rolling_deceleration_mps2
        f = self.system.field
        s_stop = speed * speed / (2 * decel) if decel > 0 else 20.0
        # Keep the search inside the field: the robot's centre (contact beyond the meeting point)
        # short of where the path meets a field line, less the margin.
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        limits = [s_stop]
        for u, b, half in ((ux, bx, f.half_length_m - p.field_margin_m), (uy, by, f.half_width_m - p.field_margin_m)):
            if abs(u) > 1e-9:
                limits.append(max((math.copysign(half, u) - b) / u - contact, 0.0))
        s_max = min(limits)
        if self.meeting is not None:
            # As far along the path as last frame's point (the seen path turns a little from
            # frame to frame with vision noise; a bounce turns it a lot).
            along, left = in_frame(self.meeting[0], self.meeting[1], bx, by, ux, uy)
            on_path = 0.0 < along <= s_max and abs(left) < 0.5
            # Late for a few frames running, not once: a seen velocity is noisy.
            late = on_path and self._slack(along, bx, by, ux, uy, speed) < -p.keep_slack_s
            self.late_frames = self.late_frames + 1 if late else 0
            if on_path and self.late_frames < p.late_frames_count:
                return along
            # Too late for it: the new point lies further along (the robot is on its way there,
            # it does not turn back toward the ball).
            start = min(max(along, 0.0), s_max) if on_path else 0.0
        else:
            start = 0.0
        # The first point along the path the robot is in time for, among evenly spaced samples,
        # then bisected between it and the sample before.
        samples = p.path_samples_count
        best_s, best_slack = s_max, -math.inf
        lo = start
        for k in range(1, samples + 1):
            s = start + (s_max - start) * k / samples
            slack = self._slack(s, bx, by, ux, uy, speed)
            if slack >= 0:
                hi = s
                for _ in range(p.search_steps_count):
                    mid = (lo + hi) / 2
                    if self._slack(mid, bx, by, ux, uy, speed) >= 0:
                        hi = mid
                    else:
                        lo = mid
                return hi
            if slack > best_slack:
                best_s, best_slack = s, slack
            lo = s
        return best_s

    def _slack(self, s: float, bx: float, by: float, ux: float, uy: float, speed: float) -> float:
        """Seconds to spare for a meeting ``s`` along the ball's path: the ball's time to get there
        less the robot's (at most ``arrive_speed_mps`` when it gets there) less the lead time."""
        decel = self.system.ball.rolling_deceleration_mps2
        if decel > 0:
            v2 = speed * speed - 2 * decel * s
            t_ball = (speed - math.sqrt(v2)) / decel if v2 > 0 else speed / decel
        else:
            t_ball = s / speed
        robot = self.system.robot
        reach = s + robot.front_distance_m + self.system.ball.radius_m  # the robot's centre, mouth on the path
        t_robot = time_to_reach(
            self.me, bx + ux * reach, by + uy * reach, robot, final_speed_mps=self.params.arrive_speed_mps
        )
        return t_ball - t_robot - self.current_lead_time_s()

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
