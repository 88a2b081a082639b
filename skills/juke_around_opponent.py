"""Juke around opponent: dribble past a defender standing or sliding between the ball and a target.

After the 2002 system's JukeAroundOpponent: it takes the ball facing the target, finds the
opponent in the way (the nearest one close to the line from the ball to the target), and
gets past it with one of several techniques, each a short sequence of steps:

- ``fake``: carry toward the wrong side of the defender, then cut back past its other side;
- ``arc``: a wide arc round the defender's side with the more room;
- ``spin``: turn its back on the defender and orbit it, body between the defender and the
  ball, until it is past.

Once the way is clear it carries the ball to the target. As in 2002, ``evaluate`` is
frustrated when the current technique has run longer than a maximum time without getting
past; ``update`` then lowers that technique's bias and switches to the one with the highest
bias (the 2002 ``pickNewTechnique``). Losing the ball is frustrating too; ``update`` then
carries slower.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import (
    RobotObservation,
    Skill,
    angle_diff,
    angle_to,
    clamp_point,
    distance,
    in_frame,
    param,
    point_at,
)


class Technique(enum.Enum):
    FAKE = "fake"
    ARC = "arc"
    SPIN = "spin"


@dataclass(frozen=True)
class JukeAroundOpponentParams:
    first_technique: Technique = param(doc="the technique tried first")
    fake_bias_frac: float = param(doc="innate preference for the fake", min=-5.0, max=5.0, step=0.1)
    arc_bias_frac: float = param(doc="innate preference for the wide arc", min=-5.0, max=5.0, step=0.1)
    spin_bias_frac: float = param(doc="innate preference for the spin", min=-5.0, max=5.0, step=0.1)
    bias_step_frac: float = param(doc="bias a technique loses when it gets frustrated", min=0.0, max=5.0, step=0.1)
    max_technique_time_s: float = param(
        doc="frustrated when a technique has run this long without getting past", min=0.5, max=20.0, step=0.1
    )
    block_width_m: float = param(
        doc="an opponent this close to the ball-target line is in the way", min=0.1, max=1.0, step=0.01
    )
    carry_speed_mps: float = param(doc="speed while dribbling", min=0.2, max=3.0, step=0.05)
    min_carry_speed_mps: float = param(
        doc="the adapted carry speed never drops below this", min=0.1, max=3.0, step=0.05
    )
    slow_down_frac: float = param(
        doc="carry speed is multiplied by this after losing the ball", min=0.3, max=1.0, step=0.05
    )
    arc_clearance_m: float = param(doc="passes the defender's centre this far to the side", min=0.2, max=1.5, step=0.01)
    pass_beyond_m: float = param(doc="keeps to the side until this far past the defender", min=0.0, max=1.5, step=0.05)
    fake_offset_m: float = param(doc="the fake goes this far to the wrong side", min=0.0, max=1.5, step=0.05)
    fake_distance_m: float = param(doc="the fake starts this far before the defender", min=0.2, max=2.0, step=0.05)
    spin_radius_m: float = param(doc="orbits the defender's centre at this radius", min=0.2, max=1.0, step=0.01)
    cross_gap_m: float = param(
        doc="never cuts across the defender's front closer than this (goes on past the near side)",
        min=0.0,
        max=1.5,
        step=0.05,
    )
    arrive_distance_m: float = param(doc="the ball this close to the target is there", min=0.02, max=0.5, step=0.01)
    lost_ball_s: float = param(doc="the ball out of the mouth this long is lost", min=0.02, max=1.0, step=0.01)


class State(enum.Enum):
    GET_BALL = "get ball"
    FAKE = "fake"  # fake: toward the wrong side
    CUT = "cut"  # fake, then arc: past the defender's side
    SPIN = "spin"
    CARRY = "carry"  # the way is clear: to the target
    ARRIVED = "arrived"


FIRST_STEP = {Technique.FAKE: State.FAKE, Technique.ARC: State.CUT, Technique.SPIN: State.SPIN}
JUKING = (State.FAKE, State.CUT, State.SPIN)


class JukeAroundOpponent(Skill):
    """Take the ball, get past the defender in the way with a juke, carry the ball on."""

    Params = JukeAroundOpponentParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target = (0.0, 0.0)
        self.state = State.GET_BALL
        self.technique: Technique | None = None
        self.biases: dict[Technique, float] | None = None  # adapted; None = from the params
        self.carry_speed_mps: float | None = None  # adapted; None = the param's
        self.switches = 0
        self.losses = 0
        self.defender_id: int | None = None
        self.side = 1.0  # +1: pass the defender on the left of the line to the target, -1 right
        self.technique_since_s = 0.0
        self.remaining_m = math.inf

    def configure(self, *, target: tuple[float, float] | list[float]) -> None:
        """``target``: where to take the ball, past the defender."""
        self.target = (float(target[0]), float(target[1]))

    # ----- helpers ---------------------------------------------------------------------------

    def bias(self) -> dict[Technique, float]:
        if self.biases is None:
            p = self.params
            self.biases = {
                Technique.FAKE: p.fake_bias_frac,
                Technique.ARC: p.arc_bias_frac,
                Technique.SPIN: p.spin_bias_frac,
            }
        return self.biases

    def speed(self) -> float:
        return self.params.carry_speed_mps if self.carry_speed_mps is None else self.carry_speed_mps

    def line(self) -> tuple[float, float, float, float, float]:
        """(ux, uy, nx, ny, length): the unit line from the ball to the target, its left normal."""
        ball, (tx, ty) = self.frame.ball, self.target
        d = distance(tx, ty, ball.x, ball.y) or 1e-6
        ux, uy = (tx - ball.x) / d, (ty - ball.y) / d
        return ux, uy, -uy, ux, d

    def in_the_way(self, r: RobotObservation, width_m: float) -> tuple[float, float] | None:
        """(along, lateral) of an opponent ahead of the ball near its line to the target, else None."""
        ball = self.frame.ball
        ux, uy, _, _, d = self.line()
        along, lateral = in_frame(r.x, r.y, ball.x, ball.y, ux, uy)
        if -0.05 < along < d + 0.1 and abs(lateral) < width_m:
            return along, lateral
        return None

    def find_defender(self) -> RobotObservation | None:
        """The opponent in the way nearest the ball (the 2002 initialize's choice)."""
        best, best_along = None, math.inf
        for r in self.frame.theirs.values():
            hit = self.in_the_way(r, self.params.block_width_m)
            if hit is not None and hit[0] < best_along:
                best, best_along = r, hit[0]
        return best

    def way_clear(self) -> bool:
        return self.find_defender() is None

    def _carry_toward(self, px: float, py: float, speed_mps: float) -> None:
        """Dribble the ball toward (px, py) without stopping there, mouth first."""
        me, cmd, rob = self.me, self.command, self.system.robot
        ball = self.frame.ball
        h = angle_to(ball.x, ball.y, px, py)
        vx, vy = math.cos(h) * speed_mps, math.sin(h) * speed_mps
        # A target this far ahead makes motion control drive at about (vx, vy).
        t = max(1 / 6, speed_mps / (2 * rob.max_acceleration_mps2))
        cmd.set_pose(*self._in_field(me.x + vx * t, me.y + vy * t), h)
        cmd.dribble, cmd.max_speed_mps = True, speed_mps
        self.debug.line(ball.x, ball.y, px, py, "orange")

    def _in_field(self, x: float, y: float) -> tuple[float, float]:
        """The point, moved inside the field lines by a robot radius."""
        f, r = self.system.field, self.system.robot.radius_m
        return clamp_point(x, y, f.half_length_m - r, f.half_width_m - r)

    def _choose_side(self, defender: RobotObservation) -> None:
        """Pass on the side away from the defender's offset from the line, else the side with
        more room; never the side where the way round runs into a touch line."""
        ball, c, f = self.frame.ball, self.params.arc_clearance_m, self.system.field
        ux, uy, nx, ny, _ = self.line()
        _, lateral = in_frame(defender.x, defender.y, ball.x, ball.y, ux, uy)

        def room(side: float) -> float:
            """How far inside the field the side point lies."""
            sx, sy = defender.x + nx * side * c, defender.y + ny * side * c
            return min(f.half_width_m - abs(sy), f.half_length_m - abs(sx))

        if abs(lateral) > 0.05:
            self.side = -math.copysign(1.0, lateral)
        else:
            self.side = 1.0 if room(1.0) >= room(-1.0) else -1.0
        if room(self.side) < 0.15:
            self.side = -self.side

    def _start(self, technique: Technique) -> None:
        self.technique = technique
        self.state = FIRST_STEP[technique]
        self.technique_since_s = self.frame.time_s
        self.spin_turned = False
        defender = self._defender()
        if defender is not None:
            self._choose_side(defender)
        # The fake's point is fixed when it starts: to the wrong side of where the ball is, a
        # little forward (short of the defender), so that a defender that follows cannot drag it along.
        p, ball = self.params, self.frame.ball
        ux, uy, nx, ny, _ = self.line()
        forward = 0.0
        if defender is not None:
            gap, _ = in_frame(defender.x, defender.y, ball.x, ball.y, ux, uy)
            forward = max(min(gap - p.fake_distance_m, 0.5), 0.0)
        off = -self.side * p.fake_offset_m
        self.fake_point = self._in_field(ball.x + ux * forward + nx * off, ball.y + uy * forward + ny * off)

    def _defender(self) -> RobotObservation | None:
        """The defender being juked: the one chosen at the start, while it is still near."""
        if self.defender_id is not None and self.defender_id in self.frame.theirs:
            return self.frame.theirs[self.defender_id]
        return None

    # ----- hooks -----------------------------------------------------------------------------

    def is_valid(self) -> bool:
        """2002: valid while an opponent is in the way (or the juke is under way)."""
        return self.initialized or self.find_defender() is not None

    def initialize(self) -> None:
        self.state = State.GET_BALL
        self.technique = None
        self.defender_id = None
        self.out_of_mouth_since_s: float | None = None
        self.lost = False
        self.timed_out = False
        self.spin_turned = False
        self.fake_point = (0.0, 0.0)

    def execute(self) -> None:
        p, ball, me = self.params, self.frame.ball, self.me
        tx, ty = self.target
        now = self.frame.time_s
        self.remaining_m = distance(tx, ty, ball.x, ball.y)
        in_mouth = self.has_ball(0.03)
        self.lost = False
        if in_mouth:
            self.out_of_mouth_since_s = None
        elif self.out_of_mouth_since_s is None:
            self.out_of_mouth_since_s = now
        if self.state is not State.GET_BALL and not in_mouth and now - self.out_of_mouth_since_s >= p.lost_ball_s:
            self.lost = True
            self.state = State.GET_BALL
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        if self.state is State.GET_BALL:
            move_to_ball.configure(target=self.target)
            move_to_ball.run()
            if not move_to_ball.is_finished(0.01):
                return
            defender = self.find_defender()
            if defender is None:
                self.state = State.CARRY
            else:
                self.defender_id = defender.robot_id
                if self.technique is None:
                    self._start(p.first_technique)
                else:  # the ball was lost mid-juke: same technique, from its first step
                    self._start(self.technique)

        if self.state in JUKING:
            defender = self._defender()
            if defender is None or self._past(defender):
                self.state = State.CARRY
            else:
                self._juke(defender)
                return
        if self.state is State.CARRY:
            back = self.find_defender()
            if back is not None and self._ahead_m(back) < 1.0:
                # A defender got back in the way: round it (the technique's timer runs on).
                self.defender_id = back.robot_id
                self._choose_side(back)
                self.state = State.SPIN if self.technique is Technique.SPIN else State.CUT
                self.spin_turned = False
                self._juke(back)
                return
        if self.state is State.CARRY and self.remaining_m > p.arrive_distance_m:
            h = angle_to(me.x, me.y, tx, ty)
            contact = self.system.robot.front_distance_m + self.system.ball.radius_m
            cmd = self.command
            cmd.set_pose(*point_at(tx, ty, h, -contact), h)
            cmd.dribble, cmd.max_speed_mps = True, self.speed()
            return
        # At the target: hold the ball there.
        self.state = State.ARRIVED
        cmd = self.command
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        cmd.set_pose(*point_at(tx, ty, me.heading, -contact), me.heading)
        cmd.dribble, cmd.max_speed_mps = True, 0.5
        if self.remaining_m > 2 * p.arrive_distance_m:
            self.state = State.CARRY

    def _ahead_m(self, r: RobotObservation) -> float:
        ball = self.frame.ball
        ux, uy, _, _, _ = self.line()
        along, _ = in_frame(r.x, r.y, ball.x, ball.y, ux, uy)
        return along

    def _past(self, defender: RobotObservation) -> bool:
        """Past it: the defender is behind the ball, or well clear of the line to the target."""
        ball = self.frame.ball
        ux, uy, _, _, d = self.line()
        along, lateral = in_frame(defender.x, defender.y, ball.x, ball.y, ux, uy)
        return along < -0.1 or (abs(lateral) > self.params.block_width_m + 0.1 and along < d) or along > d + 0.1

    def _juke(self, d: RobotObservation) -> None:
        p, ball = self.params, self.frame.ball
        # The juke's own steps take it round the defender, close by: navigation must not.
        self.command.avoid_robots = False
        if not self.has_ball() and self.state is State.SPIN and not self.spin_turned:
            # The dribbler holds only a ball it touches: settle it in before turning with it.
            me, cmd = self.me, self.command
            contact = self.system.robot.front_distance_m + self.system.ball.radius_m - 0.005
            cmd.set_pose(*point_at(ball.x, ball.y, me.heading, -contact), me.heading)
            cmd.dribble, cmd.max_speed_mps = True, 0.3
            return
        ux, uy, nx, ny, _ = self.line()
        s = self.side
        # The ball's place relative to the defender, along the line to the target.
        rel_along, rel_lateral = in_frame(ball.x, ball.y, d.x, d.y, ux, uy)
        speed = self.speed()
        if self.state is State.FAKE:
            fx, fy = self.fake_point
            self._carry_toward(fx, fy, speed)
            # Sold once there, or once as close to the defender as the fake may go.
            if distance(fx, fy, ball.x, ball.y) < 0.15 or rel_along > -p.fake_distance_m + 0.1:
                self.state = State.CUT
            return
        if self.state is State.CUT:
            c = p.arc_clearance_m
            if rel_along > -p.cross_gap_m and abs(rel_lateral) > 0.1 and rel_lateral * s < 0:
                # Too close to cut back across the defender's front (the ball would run into
                # it): go on past the side the ball is on.
                self.side = s = math.copysign(1.0, rel_lateral)
            if rel_along < -0.2:
                # Beside the defender first, a little short of it...
                px, py = d.x + nx * s * c - ux * 0.1, d.y + ny * s * c - uy * 0.1
            else:
                # ...then on past it.
                px, py = d.x + nx * s * c + ux * p.pass_beyond_m, d.y + ny * s * c + uy * p.pass_beyond_m
            self._carry_toward(px, py, speed)
            return
        # SPIN: back to the defender, orbit it on side s, the body between it and the ball.
        self._spin(d, ux, uy, s, speed)

    def _spin(self, d: RobotObservation, ux: float, uy: float, s: float, speed: float) -> None:
        p, me, cmd = self.params, self.me, self.command
        base = math.atan2(uy, ux)
        away = angle_to(d.x, d.y, me.x, me.y)
        theta = angle_diff(away, base)  # 0: beyond the defender; pi: behind it
        # Orbit through the chosen side: theta runs from behind (pi * s) down to 0.
        if s > 0 and theta < -math.radians(30):
            theta += math.tau
        elif s < 0 and theta > math.radians(30):
            theta -= math.tau
        step = math.radians(40)
        nxt = theta - step if s > 0 else theta + step
        nxt = max(nxt, 0.0) if s > 0 else min(nxt, 0.0)
        r = p.spin_radius_m
        gx, gy = point_at(d.x, d.y, base + nxt, r)
        facing_err = abs(angle_diff(away, me.heading))
        if not self.spin_turned:
            # Turn the back to the defender first, where we are.
            gx, gy = me.x, me.y
            self.spin_turned = facing_err < math.radians(25)
        cmd.set_pose(*self._in_field(gx, gy), away)
        cmd.dribble, cmd.max_speed_mps = True, speed

    def evaluate(self) -> bool:
        """Frustrated: the technique ran out of time (2002), or the ball was lost."""
        self.timed_out = (
            self.state in JUKING and self.frame.time_s - self.technique_since_s > self.params.max_technique_time_s
        )
        return not (self.lost or self.timed_out)

    def update(self) -> None:
        if self.last_evaluation is not False or self.frustrated_for_s > 0.0:
            return
        p = self.params
        if self.lost:
            self.losses += 1
            self.carry_speed_mps = max(self.speed() * p.slow_down_frac, p.min_carry_speed_mps)
        if self.timed_out and self.technique is not None:
            # 2002 pickNewTechnique: punish the one that failed, take the highest bias (ties: the
            # next one after it, in order).
            biases = self.bias()
            biases[self.technique] -= p.bias_step_frac
            order = list(Technique)
            start = order.index(self.technique) + 1
            ranked = order[start:] + order[:start]
            best = max(ranked, key=lambda t: biases[t])
            self.switches += 1
            self._start(best)

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Past the defender (2002: nobody in the way any more) with the ball in the mouth."""
        return self.state in (State.CARRY, State.ARRIVED) and self.has_ball(0.03 + tolerance) and self.way_clear()

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "technique": self.technique.value if self.technique is not None else "-",
            "side": "left" if self.side > 0 else "right",
            "switches": self.switches,
            "losses": self.losses,
            "carry_speed_mps": self.speed(),
            "remaining_m": self.remaining_m,
        }
