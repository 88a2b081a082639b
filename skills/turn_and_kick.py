"""Turn and kick: take the ball on the dribbler from wherever the robot is, turn with it, kick.

After the 2002 system's TurnAndKick: it collects the ball straight on (no going round it), then
spins about the ball with the dribbler on (its SpinAroundBall) until it faces the target, and
kicks once the aim is within a threshold. As in 2002, it watches where its kick went and adapts:
a kick that went wide tightens the threshold and slows the turn; a ball dropped while turning
slows the turn; aiming too long loosens the threshold.

A ball against a wall or in a corner cannot be collected straight on (the robot does not fit
behind it): it hands that one to pull_ball_off_wall (which hands a corner ball on to
pull_ball_off_corner) until the ball is back in the field on the dribbler, then turns from there.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_diff, angle_to, clamp, distance, param, point_at

# How far ahead of the heading the turn aims, in seconds of turning: motion control's angle
# gain (8 /s) turns at about (aim step x 8) rad/s, so 1/8 s makes the step set the turn rate.
_TURN_LEAD_S = 0.125


@dataclass(frozen=True)
class TurnAndKickParams:
    kick_speed_mps: float = param(doc="kick speed (the rules cap it at 6.5)", min=0.5, max=6.5, step=0.1)
    rolling_ball_speed_mps: float = param(
        doc="a ball faster than this is intercepted rather than collected", min=0.1, max=3.0, step=0.05
    )
    approach_speed_mps: float = param(
        doc="top speed of the last part of the approach to the ball", min=0.1, max=3.0, step=0.05
    )
    turn_speed_radps: float = param(doc="turn rate about the ball while holding it", min=0.5, max=8.0, step=0.1)
    min_turn_speed_radps: float = param(doc="adaptation never slows the turn below this", min=0.2, max=8.0, step=0.1)
    slow_down_frac: float = param(
        doc="turn rate is multiplied by this after a drop or a wide kick", min=0.3, max=1.0, step=0.05
    )
    kick_tolerance_deg: float = param(
        doc="kicks when the heading is this close to the target", min=0.2, max=15.0, step=0.1
    )
    min_kick_tolerance_deg: float = param(
        doc="adaptation never tightens the kick tolerance below this", min=0.1, max=15.0, step=0.1
    )
    max_kick_tolerance_deg: float = param(
        doc="adaptation never loosens the kick tolerance past this", min=0.2, max=20.0, step=0.1
    )
    kick_tolerance_step_deg: float = param(
        doc="tolerance added each time aiming takes too long", min=0.0, max=5.0, step=0.1
    )
    settle_speed_radps: float = param(doc="kicks only when turning slower than this", min=0.1, max=8.0, step=0.1)
    align_timeout_s: float = param(
        doc="frustrated after holding the ball this long without a kick", min=0.2, max=10.0, step=0.1
    )
    lost_ball_s: float = param(
        doc="the ball out of the mouth this long while turning is dropped", min=0.02, max=1.0, step=0.01
    )
    miss_angle_deg: float = param(
        doc="a kick that leaves this far off the target line went wide", min=0.5, max=45.0, step=0.5
    )
    check_distance_m: float = param(
        doc="judges the kick's direction once the ball has gone this far", min=0.05, max=2.0, step=0.05
    )


class State(enum.Enum):
    GET_BALL = "get ball"
    OFF_WALL = "off the wall"  # pull_ball_off_wall brings a wall or corner ball back into the field
    TURN = "turn"
    KICKED = "kicked"


class TurnAndKick(Skill):
    """Collect the ball straight on, spin about it on the dribbler to face the target, kick."""

    Params = TurnAndKickParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target: tuple[float, float] | None = None
        self.state = State.GET_BALL
        # Adapted values; None = the param's.
        self.turn_speed_radps: float | None = None
        self.kick_tolerance_deg: float | None = None
        self.drops = 0
        self.wide_kicks = 0
        self.kicks = 0
        self.aim_error_deg = 180.0
        self.kick_error_deg: float | None = None

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: where to kick (default: the centre of their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def aim(self) -> tuple[float, float]:
        return self.target if self.target is not None else self.system.field.their_goal

    def turn_speed(self) -> float:
        return self.params.turn_speed_radps if self.turn_speed_radps is None else self.turn_speed_radps

    def tolerance_deg(self) -> float:
        return self.params.kick_tolerance_deg if self.kick_tolerance_deg is None else self.kick_tolerance_deg

    def is_valid(self) -> bool:
        """A ball to take: seen, and on the carpet (not flying over the robots)."""
        ball = self.frame.ball
        return ball.seen and ball.z < self.system.robot.height_m

    def initialize(self) -> None:
        self.state = State.GET_BALL
        self.approach_from: tuple[float, float] | None = None
        self.out_of_mouth_since_s: float | None = None
        self.holding_since_s: float | None = None
        self.dropped = False
        self.kicked_at_s = 0.0
        self.kick_from = (0.0, 0.0)
        self.kick_judged = False
        self.wide = False
        self.timed_out = False

    def execute(self) -> None:
        p, me, ball = self.params, self.me, self.frame.ball
        now = self.frame.time_s
        tx, ty = self.aim()
        self.dropped = self.wide = self.timed_out = False
        cmd = self.command
        if self.state is State.KICKED:
            self._judge_kick()
            if ball.speed > 0.5 or now - self.kicked_at_s < 0.3:
                # Follow through: stand still, dribbler off, facing the target.
                cmd.set_pose(me.x, me.y, angle_to(me.x, me.y, tx, ty))
                cmd.dribble = False
                cmd.max_speed_mps = 0.0
                return
            self.state = State.GET_BALL  # the kick did not take: go again
            self.approach_from = None
        in_mouth = self.has_ball(0.03)
        if in_mouth:
            self.out_of_mouth_since_s = None
        elif self.out_of_mouth_since_s is None:
            self.out_of_mouth_since_s = now
        if self.state is State.TURN and not in_mouth and now - self.out_of_mouth_since_s >= p.lost_ball_s:
            self.dropped = True
            self.state = State.GET_BALL
            self.approach_from = None
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        facing_target = angle_to(me.x, me.y, tx, ty)
        self.aim_error_deg = math.degrees(abs(angle_diff(facing_target, me.heading)))

        off_wall = self.skill_set.get_skill("pull_ball_off_wall")
        if self.state is State.GET_BALL and not self.has_ball(0.03) and off_wall.is_valid():
            self.state = State.OFF_WALL
        if self.state is State.OFF_WALL:
            if off_wall.is_valid() and not off_wall.is_finished():
                off_wall.run()
                return
            self.state = State.GET_BALL
            self.approach_from = None

        if self.state is State.GET_BALL:
            self.holding_since_s = None
            if not self._get_ball():
                return
            self.state = State.TURN
            self.holding_since_s = now

        # TURN: spin about the ball, which stays where it is, held on the dribbler.
        if self.holding_since_s is None:
            self.holding_since_s = now
        cmd.dribble = True
        cmd.max_speed_mps = 0.0
        # Aim from the ball's position: the robot pivots about it, so the ball line is what counts.
        want = angle_to(ball.x, ball.y, tx, ty)
        step = self.turn_speed() * _TURN_LEAD_S
        h = me.heading + clamp(angle_diff(want, me.heading), -step, step)
        cmd.set_pose(*point_at(ball.x, ball.y, h, -contact), h)
        settled = abs(me.omega) <= p.settle_speed_radps
        if self.aim_error_deg <= self.tolerance_deg() and settled and self.has_ball():
            cmd.kick(p.kick_speed_mps)
            cmd.dribble = False
            self.kicks += 1
            self.kicked_at_s = now
            self.kick_from = (ball.x, ball.y)
            self.kick_judged = False
            self.state = State.KICKED
        self.debug.line(ball.x, ball.y, tx, ty, "red")

    def _get_ball(self) -> bool:
        """Take the ball on the dribbler, straight on from where we are; True once we have it.

        A rolling ball (knocked loose, or never still) is intercepted first (intercept_ball); a
        still one is approached at full speed to 0.3 m short of it, then collected with
        move_to_ball, whose "target" is set beyond the ball so that it does not go round it.
        """
        p, me, ball, cmd = self.params, self.me, self.frame.ball, self.command
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        intercept = self.skill_set.get_skill("intercept_ball")
        if ball.speed > p.rolling_ball_speed_mps + (0.0 if intercept.is_initialized() else 0.1):
            intercept.configure(target=None)
            intercept.run()
            if self.has_ball(0.01):
                intercept.uninitialize()
                return True
            return False
        dist = distance(ball.x, ball.y, me.x, me.y)
        if self.approach_from is None or dist > 0.45:
            self.approach_from = (me.x, me.y)
        ax, ay = self.approach_from
        n = distance(ball.x, ball.y, ax, ay) or 1.0
        ux, uy = (ball.x - ax) / n, (ball.y - ay) / n
        if dist > 0.45:
            cmd.set_pose(ball.x - ux * 0.3, ball.y - uy * 0.3, math.atan2(uy, ux))
            cmd.max_speed_mps = 0.0
            cmd.dribble = False
            return False
        move_to_ball.configure(target=(ball.x + ux, ball.y + uy))
        move_to_ball.run()
        cmd.dribble = dist < 0.4
        if dist < 0.4:
            cmd.max_speed_mps = min(cmd.max_speed_mps or p.approach_speed_mps, p.approach_speed_mps)
        if self.has_ball(0.01):
            move_to_ball.uninitialize()
            return True
        return False

    def _judge_kick(self) -> None:
        """Once the ball has gone check_distance_m, measure how far off the target line it left."""
        if self.kick_judged:
            return
        ball, (kx, ky) = self.frame.ball, self.kick_from
        if distance(ball.x, ball.y, kx, ky) < self.params.check_distance_m:
            return
        tx, ty = self.aim()
        went = angle_to(kx, ky, ball.x, ball.y)
        self.kick_error_deg = math.degrees(abs(angle_diff(went, angle_to(kx, ky, tx, ty))))
        self.kick_judged = True
        self.wide = self.kick_error_deg > self.params.miss_angle_deg

    def evaluate(self) -> bool:
        """Frustrated when the ball was dropped while turning, a kick went wide, or aiming drags on."""
        if self.dropped or self.wide:
            return False
        if self.state is State.TURN and self.holding_since_s is not None:
            self.timed_out = self.frame.time_s - self.holding_since_s >= self.params.align_timeout_s
            return not self.timed_out
        return True

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.dropped or self.wide:
            # Turning too fast for the dribbler, or for a clean kick: turn slower.
            self.turn_speed_radps = max(self.turn_speed() * p.slow_down_frac, p.min_turn_speed_radps)
            if self.dropped:
                self.drops += 1
            else:
                # And kick only on a finer aim.
                self.wide_kicks += 1
                self.kick_tolerance_deg = max(self.tolerance_deg() * p.slow_down_frac, p.min_kick_tolerance_deg)
        elif self.timed_out:
            # Can't line up that precisely: accept a rougher kick, and measure from now.
            self.kick_tolerance_deg = min(self.tolerance_deg() + p.kick_tolerance_step_deg, p.max_kick_tolerance_deg)
            self.holding_since_s = self.frame.time_s

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Kicked, and the ball is on its way, within ``miss_angle_deg + tolerance`` of the target line."""
        if self.state is not State.KICKED or self.frame.ball.speed < 0.5:
            return False
        ball, (kx, ky), (tx, ty) = self.frame.ball, self.kick_from, self.aim()
        went = math.atan2(ball.vy, ball.vx)
        error = math.degrees(abs(angle_diff(went, angle_to(kx, ky, tx, ty))))
        return error <= self.params.miss_angle_deg + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "aim_error_deg": self.aim_error_deg,
            "kick_error_deg": -1.0 if self.kick_error_deg is None else self.kick_error_deg,
            "turn_speed_radps": self.turn_speed(),
            "kick_tolerance_deg": self.tolerance_deg(),
            "kicks": self.kicks,
            "drops": self.drops,
            "wide_kicks": self.wide_kicks,
        }
