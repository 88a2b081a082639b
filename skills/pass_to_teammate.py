"""Pass to teammate: take the ball and kick it to a teammate running receive_pass.

It gets the ball facing the receiver (move_to_ball), turns on the dribbler to an exact aim,
and kicks once it is still, with the speed that makes the ball reach the receiver at
``arrive_speed_mps``: the ball first slides (decelerating hard until it is down to 5/7 of its
speed) and then rolls, both from the system's ball constants. The receiver is looked up
through ``strategy``: where its Destination says it is going while it still moves to its
spot, else where vision sees it; and whether its receive_pass is running. A ball lying so
close to a wall that the robot cannot get behind it facing the receiver is not this skill's:
``is_valid`` is false and the robot waits beside the ball (move_to_ball's wait) until it is free.

A receiver near a wall gets a softer pass (``near_wall_arrive_speed_mps``): a ball that bounces
off its mouth there runs into the wall or out of play.

Frustrated when a pass stops short of the receiver or gets past it, or when aiming takes
too long; ``update`` then passes harder after a short one, softer after a long one, and
accepts a rougher aim after a slow one.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import RobotObservation, Skill, angle_diff, angle_to, distance, in_frame, param, point_at


@dataclass(frozen=True)
class PassToTeammateParams:
    arrive_speed_mps: float = param(doc="the ball reaches the receiver this fast", min=0.2, max=4.0, step=0.05)
    arrive_speed_step_mps: float = param(
        doc="arrival speed change after a pass short or long", min=0.0, max=1.0, step=0.05
    )
    min_arrive_speed_mps: float = param(doc="the adapted arrival speed stays above this", min=0.1, max=4.0, step=0.05)
    max_arrive_speed_mps: float = param(doc="the adapted arrival speed stays below this", min=0.2, max=5.0, step=0.05)
    min_kick_speed_mps: float = param(doc="never kicks softer than this", min=0.2, max=6.5, step=0.05)
    aim_tolerance_deg: float = param(doc="kicks once the heading is this close to the aim", min=0.2, max=10.0, step=0.1)
    aim_tolerance_step_deg: float = param(
        doc="tolerance added each time aiming takes too long", min=0.0, max=5.0, step=0.1
    )
    max_aim_tolerance_deg: float = param(doc="the adapted tolerance never grows past this", min=0.2, max=15.0, step=0.1)
    aim_timeout_s: float = param(
        doc="frustrated after holding the ball this long without passing", min=0.1, max=5.0, step=0.05
    )
    settle_speed_mps: float = param(
        doc="kicks only once the robot moves slower than this", min=0.01, max=1.0, step=0.01
    )
    receiver_moving_mps: float = param(
        doc="a receiver faster than this is aimed at where it is going", min=0.05, max=2.0, step=0.05
    )
    short_margin_m: float = param(
        doc="a pass stopping this far short of the receiver's mouth was too soft", min=0.05, max=2.0, step=0.05
    )
    near_wall_m: float = param(
        doc="a receiver this close to a wall (centre to wall) gets a softer pass", min=0.0, max=2.0, step=0.05
    )
    near_wall_arrive_speed_mps: float = param(
        doc="the most a pass to a receiver near a wall arrives with", min=0.2, max=4.0, step=0.05
    )


class State(enum.Enum):
    GET_BALL = "get ball"
    AIM = "aim"
    PASSED = "passed"  # the ball is on its way
    DONE = "done"  # the receiver has it
    MISSED = "missed"  # it did not arrive; the receiver's own skill collects it


def ball_speed_after(v0: float, distance_m: float, slide_mps2: float, roll_mps2: float) -> float:
    """Speed of a ball kicked at ``v0`` once it has gone ``distance_m`` (0 if it stops first).

    It slides at ``slide_mps2`` until it is down to 5/7 of ``v0``, then rolls at ``roll_mps2``.
    """
    v1 = v0 * 5.0 / 7.0
    slide_m = (v0 * v0 - v1 * v1) / (2.0 * slide_mps2)
    if distance_m <= slide_m:
        return math.sqrt(max(v0 * v0 - 2.0 * slide_mps2 * distance_m, 0.0))
    v2 = v1 * v1 - 2.0 * roll_mps2 * (distance_m - slide_m)
    return math.sqrt(v2) if v2 > 0.0 else 0.0


def kick_speed_for(arrive_mps: float, distance_m: float, slide_mps2: float, roll_mps2: float) -> float:
    """The kick speed at which the ball is ``arrive_mps`` fast after ``distance_m``."""
    # Still sliding on arrival: v^2 = v0^2 - 2 a_s d (valid while arrive >= 5/7 v0).
    v0 = math.sqrt(arrive_mps * arrive_mps + 2.0 * slide_mps2 * distance_m)
    if arrive_mps >= v0 * 5.0 / 7.0:
        return v0
    # Rolling on arrival: arrive^2 = (25/49) v0^2 - 2 a_r (d - k v0^2), k = (24/49) / (2 a_s).
    k = (24.0 / 49.0) / (2.0 * slide_mps2)
    return math.sqrt((arrive_mps * arrive_mps + 2.0 * roll_mps2 * distance_m) / (25.0 / 49.0 + 2.0 * roll_mps2 * k))


class PassToTeammate(Skill):
    """Kick the ball to a teammate so that it arrives at a speed it can take."""

    Params = PassToTeammateParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.receiver_id = 1
        self.state = State.GET_BALL
        self.arrive_speed_mps: float | None = None  # adapted; None = the param's
        self.aim_tolerance_deg: float | None = None  # adapted; None = the param's
        self.passes = self.short_passes = self.long_passes = 0
        self.kick_speed_mps = 0.0
        self.aim_x = self.aim_y = 0.0
        self.pass_distance_m = 0.0

    def configure(self, *, receiver_id: int = 1) -> None:
        """``receiver_id``: our robot that takes the pass (running receive_pass)."""
        self.receiver_id = int(receiver_id)

    def arrive_speed(self) -> float:
        return self.params.arrive_speed_mps if self.arrive_speed_mps is None else self.arrive_speed_mps

    def tolerance_deg(self) -> float:
        return self.params.aim_tolerance_deg if self.aim_tolerance_deg is None else self.aim_tolerance_deg

    def receiver(self) -> RobotObservation | None:
        return self.frame.ours.get(self.receiver_id)

    def receiver_ready(self) -> bool:
        """The receiver runs receive_pass, or runs no skill at all (it just stands there)."""
        try:
            skill_set = self.strategy.skill_set(self.receiver_id)
        except KeyError:
            return False
        receive = skill_set.skills.get("receive_pass")
        if receive is not None and receive.is_initialized():
            return True
        return not any(skill.is_initialized() for skill in skill_set.skills.values())

    def aim_point(self) -> tuple[float, float]:
        """Where to pass: the receiver, or where it is going while it still runs to its spot."""
        r = self.receiver()
        if r is None:
            return self.aim_x, self.aim_y
        if math.hypot(r.vx, r.vy) > self.params.receiver_moving_mps:
            dest = self.strategy.destination(self.receiver_id)
            return dest.x, dest.y
        return r.x, r.y

    def receiver_has_ball(self) -> bool:
        """Vision sees the ball in the receiver's mouth."""
        r, ball, rob = self.receiver(), self.frame.ball, self.system.robot
        if r is None:
            return False
        ahead, left = in_frame(ball.x, ball.y, r.x, r.y, math.cos(r.heading), math.sin(r.heading))
        reach = rob.front_distance_m + self.system.ball.radius_m + rob.mouth_catch_distance_m + 0.02
        return rob.front_distance_m - 0.01 <= ahead <= reach and abs(left) <= rob.mouth_half_width_m

    def is_valid(self) -> bool:
        """A receiver to pass to, and a ball the robot can take facing it: not one lying so close
        to a wall that the robot cannot get behind it (that is pull_ball_off_wall's)."""
        if self.receiver() is None or self.receiver_id == self.robot_id:
            return False
        if self.state is not State.GET_BALL or self.has_ball(0.03):
            return True
        return self.skill_set.get_skill("move_to_ball").fits_behind_ball(*self.aim_point())

    def initialize(self) -> None:
        self.state = State.GET_BALL
        self.holding_since_s: float | None = None
        self.kicked_at_s = 0.0
        self.result: str | None = None  # "short" / "long" for the frame a pass is judged

    def execute(self) -> None:
        p, ball, me, cmd = self.params, self.frame.ball, self.me, self.command
        self.result = None
        if self.state is State.PASSED:
            self._watch()
            cmd.set_pose(me.x, me.y, me.heading)
            cmd.dribble, cmd.max_speed_mps = False, 0.0
            return
        if self.state in (State.DONE, State.MISSED):
            if self.state is State.MISSED and ball.speed < 0.2 and self._nearer_us():
                self.state = State.GET_BALL  # it stopped near us: pass again
            else:
                cmd.set_pose(me.x, me.y, me.heading)
                cmd.dribble, cmd.max_speed_mps = False, 0.0
                return
        self.aim_x, self.aim_y = self.aim_point()
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        self.debug.line(ball.x, ball.y, self.aim_x, self.aim_y, "green")
        if self.state is State.GET_BALL or not self.has_ball(0.03):
            move_to_ball.configure(target=(self.aim_x, self.aim_y))
            move_to_ball.run()
            if not move_to_ball.is_finished(0.01):
                self.state, self.holding_since_s = State.GET_BALL, None
                return
        # The ball on the dribbler: turn on the spot to the exact aim.
        self.state = State.AIM
        self._settle_on_ball(self.aim_x, self.aim_y)
        if self.holding_since_s is None:
            self.holding_since_s = self.frame.time_s
        cmd.dribble = True
        error = abs(angle_diff(angle_to(me.x, me.y, self.aim_x, self.aim_y), me.heading))
        still = math.hypot(me.vx, me.vy) < p.settle_speed_mps
        if error <= math.radians(self.tolerance_deg()) and still and self.has_ball() and self.receiver_ready():
            self._kick()

    def _kick(self) -> None:
        p, ball, cmd = self.params, self.frame.ball, self.command
        b, rob = self.system.ball, self.system.robot
        # Size the kick for the distance to the receiver's mouth (it faces the ball).
        d = max(distance(self.aim_x, self.aim_y, ball.x, ball.y) - rob.front_distance_m - b.radius_m, 0.1)
        arrive = self.arrive_speed()
        f = self.system.field
        if min(f.wall_x_m - abs(self.aim_x), f.wall_y_m - abs(self.aim_y)) < p.near_wall_m:
            # A ball that bounces off the receiver's mouth there runs into the wall: pass softer.
            arrive = min(arrive, p.near_wall_arrive_speed_mps)
        v0 = kick_speed_for(arrive, d, b.sliding_deceleration_mps2, b.rolling_deceleration_mps2)
        self.kick_speed_mps = max(p.min_kick_speed_mps, min(v0, rob.max_kick_speed_mps))
        self.pass_distance_m = d
        cmd.kick(self.kick_speed_mps)
        cmd.dribble = False
        self.passes += 1
        self.kicked_at_s = self.frame.time_s
        self.pass_from = (ball.x, ball.y)
        self.state = State.PASSED

    def _nearer_us(self) -> bool:
        ball, me, r = self.frame.ball, self.me, self.receiver()
        if r is None:
            return True
        return distance(ball.x, ball.y, me.x, me.y) < distance(ball.x, ball.y, r.x, r.y)

    def _watch(self) -> None:
        """Follow the pass: arrived, stopped short, or got past the receiver."""
        ball, r = self.frame.ball, self.receiver()
        if self.receiver_has_ball():
            self.state = State.DONE
            return
        if r is None or self.frame.time_s - self.kicked_at_s < 0.2:
            return
        fx, fy = self.pass_from
        dx, dy = r.x - fx, r.y - fy
        d = math.hypot(dx, dy) or 1e-6
        along = ((ball.x - fx) * dx + (ball.y - fy) * dy) / d  # how far the ball got toward the receiver
        mouth = d - self.system.robot.front_distance_m - self.system.ball.radius_m
        if ball.speed < 0.15 and along < mouth - self.params.short_margin_m:
            self.result, self.state = "short", State.MISSED
        elif along > d + 0.3 and ball.speed > 0.3:
            self.result, self.state = "long", State.MISSED

    def _settle_on_ball(self, tx: float, ty: float) -> None:
        """Ball on the dribbler: pivot round the ball to face (tx, ty), the mouth pressed onto it."""
        ball, cmd = self.frame.ball, self.command
        h = angle_to(ball.x, ball.y, tx, ty)
        pressed_m = self.system.robot.front_distance_m + self.system.ball.radius_m - 0.005
        cmd.set_pose(*point_at(ball.x, ball.y, h, -pressed_m), h)
        cmd.dribble, cmd.max_speed_mps = True, 0.5

    def evaluate(self) -> bool:
        """Frustrated the frame a pass is judged short or long, and while aiming too long."""
        if self.result is not None:
            return False
        if self.state is State.AIM and self.holding_since_s is not None:
            return self.frame.time_s - self.holding_since_s < self.params.aim_timeout_s
        return True

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.result == "short":
            self.short_passes += 1
            self.arrive_speed_mps = min(self.arrive_speed() + p.arrive_speed_step_mps, p.max_arrive_speed_mps)
        elif self.result == "long":
            self.long_passes += 1
            self.arrive_speed_mps = max(self.arrive_speed() - p.arrive_speed_step_mps, p.min_arrive_speed_mps)
        elif self.state is State.AIM:
            # Cannot line up that precisely: accept a rougher aim, and measure from now.
            self.aim_tolerance_deg = min(self.tolerance_deg() + p.aim_tolerance_step_deg, p.max_aim_tolerance_deg)
            self.holding_since_s = self.frame.time_s

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Passed, and the receiver has the ball."""
        return self.state is State.DONE or (self.state is State.PASSED and self.receiver_has_ball())

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "arrive_speed_mps": self.arrive_speed(),
            "kick_speed_mps": self.kick_speed_mps,
            "pass_distance_m": self.pass_distance_m,
            "aim_tolerance_deg": self.tolerance_deg(),
            "passes": self.passes,
            "short_passes": self.short_passes,
            "long_passes": self.long_passes,
        }
