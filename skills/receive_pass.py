"""Receive pass: get in the ball's path, face it with the dribbler on, and give with it as it arrives.

After the 2002 system's ReceivePass: the receiver waits at its spot facing the ball; once the
ball is passed it moves square to the pass (the 2002 "line of interest", bounded by
``max_reach_m`` so it does not wander off) into the ball's path, facing the ball with the
dribbler on, going back along the path (up to ``max_backoff_m``) when the ball would beat it
across. Where the 2002 skill charged a ball rolling straight at it, this one cushions: as the
ball arrives it backs off along the path at a fraction of the ball's speed, so the ball meets
the mouth softly instead of bouncing off (the dribbler holds a ball that meets it at up to
about 2.5 m/s). A pass that stops short is collected (move_to_ball), as the 2002 skill charged a
slow ball nobody had; one that got past is chased down (intercept_ball).

The ball's path is the line through its recent positions (the tracker's velocity lags after a
kick), and targets are led by the robot's velocity times the vision delay, or motion control,
steering on a late pose, overshoots the path by a few centimetres: a mouth is 10 cm wide.

Its targets are not clamped here: navigation keeps them within the field lines (and lets a
target at the ball into the run-off), so it meets a pass along the touch line in the field; a
pass that has run over the line is out of play. If the ball bounces off the mouth,
``update`` gives more next time; if it gets past the robot, ``update`` makes it aim to be in
place earlier (a longer lead time).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, distance, in_frame, param, point_at, time_to_reach

# The ball's path is the line through its last positions: this many frames, once they span this far.
_TRACK_FRAMES = 20
_TRACK_MIN_M = 0.15


@dataclass(frozen=True)
class ReceivePassParams:
    pass_speed_mps: float = param(doc="a ball coming our way faster than this is a pass", min=0.1, max=3.0, step=0.05)
    slow_ball_speed_mps: float = param(
        doc="a ball slower than this that nobody holds is collected", min=0.05, max=2.0, step=0.05
    )
    max_reach_m: float = param(
        doc="moves at most this far from its spot to get in the ball's path", min=0.1, max=3.0, step=0.05
    )
    max_backoff_m: float = param(
        doc="meets the ball at most this far behind its spot, along the path", min=0.0, max=2.0, step=0.05
    )
    lead_time_s: float = param(
        doc="aims to be in the ball's path this long before the ball", min=0.0, max=1.5, step=0.02
    )
    lead_time_step_s: float = param(doc="lead time added after each pass that got past", min=0.0, max=0.5, step=0.01)
    max_lead_time_s: float = param(doc="lead time never grows past this", min=0.0, max=2.0, step=0.05)
    cushion_start_s: float = param(
        doc="starts giving this much earlier than needed to reach the give speed", min=0.0, max=1.0, step=0.01
    )
    give_frac: float = param(doc="gives back at this fraction of the ball's speed", min=0.0, max=0.95, step=0.05)
    give_step_frac: float = param(
        doc="give fraction added after each ball that bounced off", min=0.0, max=0.3, step=0.01
    )
    max_give_frac: float = param(doc="give fraction never grows past this", min=0.0, max=0.95, step=0.05)
    miss_distance_m: float = param(
        doc="the ball this far past the mouth, not held, is a miss", min=0.05, max=1.0, step=0.01
    )
    vision_delay_s: float = param(
        doc="leads its targets by its velocity times this (vision's delay)", min=0.0, max=0.2, step=0.005
    )
    bounce_speed_mps: float = param(
        doc="the ball leaving the mouth faster than this is a bounce", min=0.05, max=2.0, step=0.05
    )


class State(enum.Enum):
    WAIT = "wait"  # no pass yet: at the spot, facing the ball
    GET_IN_LINE = "get in line"  # a pass: to where its path crosses our line
    CUSHION = "cushion"  # the ball arriving: give with it
    COLLECT = "collect"  # a pass that stopped short: go and get it
    CHASE = "chase"  # a pass that got past: chase it down (intercept_ball)
    HOLD = "hold"  # got it


class ReceivePass(Skill):
    """Wait for a pass, get in its path, and take it softly on the dribbler."""

    Params = ReceivePassParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.passer_id: int | None = None
        self.state = State.WAIT
        # Adapted values; None = the param's.
        self.lead_time_s: float | None = None
        self.give_frac: float | None = None
        self.misses = 0
        self.bounces = 0
        self.spot = (0.0, 0.0)
        self.track: list[tuple[float, float]] = []  # the ball's recent positions while passed
        self.meet_x = self.meet_y = 0.0
        self.meet_at: tuple[float, float] | None = None  # the meeting point chosen for this pass
        self.off_line_m = 0.0

    def configure(self, *, passer_id: int | None = None) -> None:
        """``passer_id``: our teammate who passes: only a ball that leaves it is the pass (other
        balls rolling by are not). None: any ball coming our way is."""
        self.passer_id = None if passer_id is None else int(passer_id)

    def lead_time(self) -> float:
        return self.params.lead_time_s if self.lead_time_s is None else self.lead_time_s

    def give(self) -> float:
        return self.params.give_frac if self.give_frac is None else self.give_frac

    def is_valid(self) -> bool:
        """A ball on the carpet to receive, and (with a passer) a passer on the field."""
        if self.passer_id is not None and self.passer_id not in self.frame.ours:
            return False
        return self.frame.ball.z < self.system.robot.height_m

    def initialize(self) -> None:
        self.state = State.WAIT
        self.spot = (self.me.x, self.me.y)
        self.missed = self.bounced = False
        self.was_close = False
        self.passed_us = False
        self.pass_seen = False
        self.passer_had_ball = False

    def _coming(self) -> tuple[float, float, float, float] | None:
        """(ux, uy, along, off_line) of a ball coming our way, else None.

        ``along``: how far the ball is from the point of its path nearest our spot (> 0: still
        to come); ``off_line``: the spot's signed distance from the path.
        """
        ball = self.frame.ball
        speed = ball.speed
        if speed < self.params.pass_speed_mps or (self.passer_id is not None and not self.passer_had_ball):
            self.track.clear()
            return None
        ux, uy = self._direction(ball.x, ball.y, ball.vx / speed, ball.vy / speed)
        sx, sy = self.spot
        along, off = in_frame(sx, sy, ball.x, ball.y, ux, uy)
        if along <= 0.0 and self.state not in (State.CUSHION, State.GET_IN_LINE):
            return None
        if abs(off) > self.params.max_reach_m + 0.5 and self.state is State.WAIT:
            return None  # not for us
        return ux, uy, along, off

    def _direction(self, x: float, y: float, vx: float, vy: float) -> tuple[float, float]:
        """The ball's heading, from the line through its recent positions (steadier than the
        tracker's velocity, which lags after a kick); the velocity's (vx, vy) until that is long."""
        track = self.track
        track.append((x, y))
        if len(track) > _TRACK_FRAMES:
            track.pop(0)
        dx, dy = x - track[0][0], y - track[0][1]
        n = math.hypot(dx, dy)
        if n < _TRACK_MIN_M:
            return vx, vy
        ux, uy = dx / n, dy / n
        if ux * vx + uy * vy < math.cos(math.radians(25)):
            # It turned (a deflection, a bounce): start a new line from here.
            del track[:-2]
            return vx, vy
        return ux, uy

    def execute(self) -> None:
        p, me, ball = self.params, self.me, self.frame.ball
        cmd = self.command
        rob = self.system.robot
        contact = rob.front_distance_m + self.system.ball.radius_m
        self.missed = self.bounced = False
        held = self.has_ball()
        to_ball = angle_to(me.x, me.y, ball.x, ball.y)
        dist = distance(ball.x, ball.y, me.x, me.y)
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        intercept = self.skill_set.get_skill("intercept_ball")

        if held:
            self._enter(State.HOLD)
            # Keep the mouth on the ball (the dribbler needs it within its reach) and stop there.
            cmd.set_pose(*point_at(ball.x, ball.y, me.heading, -contact), me.heading)
            cmd.dribble = True
            cmd.max_speed_mps = 0.5
            self.was_close = True
            return

        # Did the ball just come off the mouth?
        if self.was_close and dist > contact + 0.05:
            away = (ball.vx - me.vx) * math.cos(to_ball) + (ball.vy - me.vy) * math.sin(to_ball)
            self.bounced = away > p.bounce_speed_mps
            self.was_close = False
        if dist < contact + 0.03:
            self.was_close = True

        passer = self.frame.ours.get(self.passer_id) if self.passer_id is not None else None
        if passer is not None and distance(passer.x, passer.y, ball.x, ball.y) < 0.3:
            self.passer_had_ball = True  # a ball that leaves it now is the pass
        coming = self._coming()
        if coming is not None:
            self.pass_seen = True
            ux, uy, _, _ = coming
            # The ball relative to the robot along its path: < 0 means it got past us.
            past = (me.x - ball.x) * ux + (me.y - ball.y) * uy
            if past < -p.miss_distance_m:
                if not self.passed_us:
                    self.missed = self.passed_us = True
                coming = None
            else:
                self.passed_us = False

        if coming is None and self.pass_seen and ball.speed >= p.slow_ball_speed_mps:
            # It got past (or bounced away): chase it down.
            self._enter(State.CHASE)
            intercept.configure(target=None)
            intercept.run()
            return
        if coming is None and self.pass_seen:
            # A pass that stopped short, or a loose ball: go and get it, straight on.
            self._enter(State.COLLECT)
            n = dist or 1.0
            move_to_ball.configure(target=(ball.x + (ball.x - me.x) / n, ball.y + (ball.y - me.y) / n))
            move_to_ball.run()
            cmd.dribble = dist < 0.4
            return

        if coming is None:
            # WAIT: at the spot, facing the ball, dribbler ready.
            self._enter(State.WAIT)
            sx, sy = self.spot
            cmd.set_pose(sx, sy, angle_to(sx, sy, ball.x, ball.y))
            cmd.dribble = True
            cmd.max_speed_mps = 0.0
            return

        ux, uy, along, off = coming
        speed = ball.speed
        facing_ball = math.atan2(-uy, -ux)
        # Gap between the ball and the mouth along the path; how far the robot is off the path.
        along_me, left_me = in_frame(me.x, me.y, ball.x, ball.y, ux, uy)
        gap = along_me - contact
        self.off_line_m = abs(left_me)
        on_line = self.off_line_m < rob.mouth_half_width_m * (1.0 if self.state is State.CUSHION else 0.6)
        # Start giving early enough to be backing off at give_frac of the ball's speed when it
        # arrives (accelerating at the robot's limit), plus cushion_start_s of margin.
        a = rob.max_acceleration_mps2
        t_acc = self.give() * speed / a
        give_gap = speed * t_acc - 0.5 * a * t_acc * t_acc + p.cushion_start_s * speed * (1 - self.give())
        if (gap < give_gap or self.state is State.CUSHION) and on_line:
            self._enter(State.CUSHION)
            # Back off along the path at a fraction of the ball's speed, mouth on the line.
            back = 0.5
            px, py = ball.x + ux * (gap + contact + back), ball.y + uy * (gap + contact + back)
            self._set_led(px, py, facing_ball)
            cmd.max_speed_mps = max(self.give() * speed, 0.05)
            cmd.dribble = True
            self.meet_x, self.meet_y = px, py
            return
        self._enter(State.GET_IN_LINE)
        mx, my = self._meeting_point(ux, uy, off, speed)
        self.meet_x, self.meet_y = mx, my
        self._set_led(mx + ux * contact, my + uy * contact, facing_ball)
        cmd.max_speed_mps = 0.0
        cmd.dribble = True
        self.debug.line(ball.x, ball.y, mx, my, "cyan")
        self.debug.circle(mx, my, 0.05, "cyan")

    def _set_led(self, x: float, y: float, heading: float) -> None:
        """Command (x, y), less our velocity times vision_delay_s: motion control steers on a
        pose that vision shows late, and would overshoot the ball's line by that much."""
        me, lag = self.me, self.params.vision_delay_s
        self.command.set_pose(x - me.vx * lag, y - me.vy * lag, heading)

    def _meeting_point(self, ux: float, uy: float, off: float, speed: float) -> tuple[float, float]:
        """Where on the ball's path to put the mouth: straight across from the robot, or further
        back along the path (up to max_backoff_m behind our spot) if it would not be there lead
        time early."""
        p, ball, me = self.params, self.frame.ball, self.me
        limits = self.system.robot
        decel = self.system.ball.rolling_deceleration_mps2
        contact = limits.front_distance_m + self.system.ball.radius_m
        sx, sy = self.spot
        # Our line: through the spot, square to the path; stay within max_reach_m of the spot.
        if abs(off) > p.max_reach_m:
            # Out of reach: wait at the end of our line nearest the path.
            k = math.copysign(p.max_reach_m, off)
            return sx + uy * k, sy - ux * k
        along_me, left_me = in_frame(me.x, me.y, ball.x, ball.y, ux, uy)
        s0 = max(0.0, along_me - contact)
        lateral = abs(left_me)
        if lateral < 2 * limits.radius_m:
            # Nearly in the path already: stay where we are along it (no jumping back and forth).
            self.meet_at = None
            return ball.x + ux * s0, ball.y + uy * s0
        # Across the path we must stop on the line (an accelerate-brake move); along it, not.
        v, a = limits.max_speed_mps, limits.max_acceleration_mps2
        t_lateral = 2 * math.sqrt(lateral / a) if lateral < v * v / a else lateral / v + v / a

        def slack(s: float) -> float:
            """Ball's time to s along its path, less ours to put the mouth there."""
            v2 = speed * speed - 2 * decel * s
            if v2 <= 0.0:
                return math.inf  # it stops short of there: collecting it is another matter
            t_ball = (speed - math.sqrt(v2)) / decel if decel > 0 else s / speed
            tx, ty = ball.x + ux * (s + contact), ball.y + uy * (s + contact)
            return t_ball - max(time_to_reach(me, tx, ty, limits), t_lateral)

        # The furthest back we go: max_backoff_m past the spot, along the path.
        s_limit = max((sx - ball.x) * ux + (sy - ball.y) * uy - contact + p.max_backoff_m, s0)
        s_from = s0
        if self.meet_at is not None:
            # Keep the point chosen before (moved onto the path as vision refines it) while we
            # can still make it; else move it further back, never forward: a target that
            # wanders makes the robot overshoot the path.
            mx, my = self.meet_at
            s_old = (mx - ball.x) * ux + (my - ball.y) * uy
            if s_old > 0.0 and slack(s_old) >= -0.05:
                return self._keep(ball.x + ux * s_old, ball.y + uy * s_old)
            s_from = max(s_old, s0)
        s = s_from
        lead = self.lead_time()
        while s < s_limit and slack(s) < lead:
            s += 0.05
        s = min(s, s_limit)
        return self._keep(ball.x + ux * s, ball.y + uy * s)

    def _keep(self, x: float, y: float) -> tuple[float, float]:
        """Remember (x, y) as the meeting point; return it. (Navigation keeps every target
        within the field and the run-off a robot may use by the wall.)"""
        self.meet_at = (x, y)
        return self.meet_at

    def _enter(self, state: State) -> None:
        if state is not State.GET_IN_LINE:
            self.meet_at = None
        self.state = state

    def evaluate(self) -> bool:
        """Frustrated the frame the ball bounced off the mouth or got past the robot."""
        return not (self.missed or self.bounced)

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.bounced:
            # Came off the mouth: give more next time.
            self.bounces += 1
            self.give_frac = min(self.give() + p.give_step_frac, p.max_give_frac)
        if self.missed:
            # Got past: be in its path earlier next time.
            self.misses += 1
            self.lead_time_s = min(self.lead_time() + p.lead_time_step_s, p.max_lead_time_s)

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball in the mouth, (nearly) at rest relative to the robot."""
        if not self.has_ball(0.02 + tolerance):
            return False
        me, ball = self.me, self.frame.ball
        return math.hypot(ball.vx - me.vx, ball.vy - me.vy) < 0.3 + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "ball_speed_mps": float(self.frame.ball.speed),
            "off_line_m": float(self.off_line_m),
            "lead_time_s": self.lead_time(),
            "give_frac": self.give(),
            "misses": self.misses,
            "bounces": self.bounces,
            "meet_x_m": float(self.meet_x),
            "meet_y_m": float(self.meet_y),
        }
