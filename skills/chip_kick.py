"""Chip kick: chip the ball over a robot in the way so that it comes down near a target.

The kicker launches a chip at the system's chip angle; the ball flies over robots while it is
higher than their height, lands, bounces lower and lower and rolls on. The skill takes the
ball facing the target (move_to_ball) and picks the chip speed from the flight parabola: the
ball should first come down on the target, but never so short that it would not clear the
opponent in the way (above robot height plus a margin over the whole of that robot). A
blocker too close to the ball to clear is backed away from first: the robot pulls the ball
back with the dribbler.

A ball lying against a wall, where the robot cannot get behind it facing the target, is not
this skill's: ``is_valid`` is false and the robot waits beside it (move_to_ball's wait).

Finished when the ball came down beyond the blocker within ``landing_tolerance_m`` of the
target. Frustrated when a chip hits the blocker or comes down short of it, or when aiming
takes too long; ``update`` then chips higher (a larger height margin) or pulls back further.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import RobotObservation, Skill, angle_diff, angle_to, distance, in_frame, param, point_at

GRAVITY_MPS2 = 9.81


@dataclass(frozen=True)
class ChipKickParams:
    height_margin_m: float = param(doc="the ball passes this much above a robot's top", min=0.0, max=0.5, step=0.01)
    height_margin_step_m: float = param(
        doc="margin added after a chip that failed to clear", min=0.0, max=0.2, step=0.01
    )
    max_height_margin_m: float = param(doc="the adapted margin never grows past this", min=0.0, max=1.0, step=0.01)
    edge_margin_m: float = param(doc="counts the blocker this much wider than it is", min=0.0, max=0.2, step=0.005)
    block_width_m: float = param(
        doc="an opponent this close to the ball-target line is in the way", min=0.05, max=1.0, step=0.01
    )
    landing_tolerance_m: float = param(
        doc="coming down this close to the target finishes", min=0.05, max=2.0, step=0.05
    )
    aim_tolerance_deg: float = param(
        doc="chips once the heading is this close to the target", min=0.2, max=10.0, step=0.1
    )
    aim_timeout_s: float = param(
        doc="frustrated after holding the ball this long without chipping", min=0.1, max=5.0, step=0.05
    )
    settle_speed_mps: float = param(
        doc="chips only once the robot moves slower than this", min=0.01, max=1.0, step=0.01
    )
    pull_back_m: float = param(
        doc="pulls the ball back this far from a blocker too close to clear", min=0.05, max=1.5, step=0.05
    )


class State(enum.Enum):
    GET_BALL = "get ball"
    PULL_BACK = "pull back"  # the blocker is too close to clear: drag the ball away from it
    AIM = "aim"
    IN_FLIGHT = "in flight"
    LANDED = "landed"  # came down near the target, past the blocker
    FAILED = "failed"  # hit the blocker or came down short; get the ball again


class ChipKick(Skill):
    """Take the ball and chip it over the robot in the way, to come down on a target."""

    Params = ChipKickParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target = (0.0, 0.0)
        self.state = State.GET_BALL
        self.height_margin_m: float | None = None  # adapted; None = the param's
        self.pull_back_m: float | None = None  # adapted; None = the param's
        self.chips = self.failures = 0
        self.chip_speed_mps = 0.0
        self.landing_m = 0.0
        self.landed_at: tuple[float, float] | None = None
        self.max_z_m = 0.0

    def configure(self, *, target: tuple[float, float] | list[float]) -> None:
        """``target``: where the ball should come down."""
        self.target = (float(target[0]), float(target[1]))

    def margin(self) -> float:
        return self.params.height_margin_m if self.height_margin_m is None else self.height_margin_m

    def pull_m(self) -> float:
        return self.params.pull_back_m if self.pull_back_m is None else self.pull_back_m

    # ----- flight ---------------------------------------------------------------------------

    def blocker(self) -> tuple[RobotObservation, float] | None:
        """(robot, distance along the line) of the opponent in the way nearest the ball."""
        ball, (tx, ty) = self.frame.ball, self.target
        d = distance(tx, ty, ball.x, ball.y) or 1e-6
        ux, uy = (tx - ball.x) / d, (ty - ball.y) / d
        best = None
        for r in self.frame.theirs.values():
            along, left = in_frame(r.x, r.y, ball.x, ball.y, ux, uy)
            if 0.0 < along < d and abs(left) < self.params.block_width_m and (best is None or along < best[1]):
                best = (r, along)
        return best

    def min_landing_m(self, along_m: float) -> float:
        """Shortest first landing that clears a robot ``along_m`` ahead (inf: cannot at all).

        At launch angle a the height after x is z = x tan a (1 - x / L) for a first landing at
        L; it must exceed robot height + margin over the robot's whole width.
        """
        rob, ball = self.system.robot, self.system.ball
        h = rob.height_m + self.margin()
        half = rob.radius_m + ball.radius_m + self.params.edge_margin_m
        tan_a = math.tan(math.radians(rob.chip_angle_deg))
        need = 0.0
        for x in (along_m - half, along_m + half):
            room = x * tan_a - h  # L must satisfy x tan_a (1 - x/L) > h, i.e. L > x^2 tan_a / room
            if room <= 0:
                return math.inf
            need = max(need, x * x * tan_a / room)
        return need

    def max_landing_m(self) -> float:
        rob = self.system.robot
        return rob.max_kick_speed_mps**2 * math.sin(2 * math.radians(rob.chip_angle_deg)) / GRAVITY_MPS2

    def chip_speed_for(self, landing_m: float) -> float:
        a = math.radians(self.system.robot.chip_angle_deg)
        return math.sqrt(landing_m * GRAVITY_MPS2 / math.sin(2 * a))

    # ----- hooks -----------------------------------------------------------------------------

    def is_valid(self) -> bool:
        """Not while the ball lies against a wall, where the robot cannot get behind it facing
        the target (move_to_ball waits beside it); always once the ball is in the mouth."""
        if self.state is not State.GET_BALL or self.has_ball(0.03):
            return True
        return self.skill_set.get_skill("move_to_ball").fits_behind_ball(*self.target)

    def initialize(self) -> None:
        self.state = State.GET_BALL
        self.holding_since_s: float | None = None
        self.chipped_at_s = 0.0
        self.failed_now = False
        self.pull_from: tuple[float, float] | None = None
        self.gripped = False
        self.pull_backs = 0  # this time round; frustrated once it takes too many

    def execute(self) -> None:
        p, ball, me, cmd = self.params, self.frame.ball, self.me, self.command
        self.failed_now = False
        if self.state is State.IN_FLIGHT:
            self._watch()
            cmd.set_pose(me.x, me.y, me.heading)
            cmd.dribble, cmd.max_speed_mps = False, 0.0
            return
        if self.state is State.LANDED:
            cmd.set_pose(me.x, me.y, me.heading)
            cmd.dribble, cmd.max_speed_mps = False, 0.0
            return
        if self.state is State.FAILED:
            if ball.speed > 0.3:
                cmd.set_pose(me.x, me.y, me.heading)
                return  # let it settle, then get it again
            self.state = State.GET_BALL
        if self.state is State.PULL_BACK:
            self._pull_back()
            return
        tx, ty = self.target
        move_to_ball = self.skill_set.get_skill("move_to_ball")
        self.debug.line(ball.x, ball.y, tx, ty, "purple")
        if self.state is State.GET_BALL or not self.has_ball(0.03):
            move_to_ball.configure(target=self.target)
            move_to_ball.run()
            if not move_to_ball.is_finished(0.01):
                self.state, self.holding_since_s = State.GET_BALL, None
                return
        # The ball on the dribbler: turn on the spot to the exact aim.
        self.state = State.AIM
        self._settle_on_ball(tx, ty)
        if self.holding_since_s is None:
            self.holding_since_s = self.frame.time_s
        cmd.dribble = True
        # How far to chip: onto the target, but far enough to clear the blocker.
        landing = distance(tx, ty, ball.x, ball.y)
        blocker = self.blocker()
        if blocker is not None:
            need = self.min_landing_m(blocker[1])
            if need > self.max_landing_m():
                # Too close to clear: pull the ball back, away from it, and try again.
                self.state, self.pull_from, self.gripped = State.PULL_BACK, (ball.x, ball.y), False
                self.pull_backs += 1
                self._pull_back()
                return
            landing = max(landing, need)
        self.landing_m = landing
        error = abs(angle_diff(angle_to(me.x, me.y, tx, ty), me.heading))
        still = math.hypot(me.vx, me.vy) < p.settle_speed_mps
        if error <= math.radians(p.aim_tolerance_deg) and still and self.has_ball():
            self.chip_speed_mps = self.chip_speed_for(landing)
            cmd.kick(self.chip_speed_mps, chip=True)
            cmd.dribble = False
            self.chips += 1
            self.chipped_at_s = self.frame.time_s
            self.max_z_m = 0.0
            self.landed_at = None
            self.state = State.IN_FLIGHT
            self.pull_backs = 0

    def _pull_back(self) -> None:
        """Drag the ball straight back from the target with the dribbler, facing the target.

        First the ball is settled into the mouth (the dribbler only holds what it touches).
        """
        me, ball, cmd = self.me, self.frame.ball, self.command
        tx, ty = self.target
        fx, fy = self.pull_from or (ball.x, ball.y)
        h = angle_to(fx, fy, tx, ty)
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        if not self.gripped:
            self._settle_on_ball(tx, ty)
            self.gripped = self.has_ball()
            return
        gx, gy = point_at(fx, fy, h, -(self.pull_m() + contact))
        cmd.set_pose(gx, gy, h)
        cmd.dribble, cmd.max_speed_mps = True, 0.6
        if not self.has_ball(0.04):
            self.state = State.GET_BALL  # lost it on the way: take it again
        elif distance(gx, gy, me.x, me.y) < 0.03:
            self.state = State.AIM

    def _watch(self) -> None:
        """Follow the chip: where it first comes down, and whether it cleared the blocker."""
        ball, (tx, ty) = self.frame.ball, self.target
        self.max_z_m = max(self.max_z_m, ball.z)
        if self.frame.time_s - self.chipped_at_s < 0.1:
            return
        low = ball.z < 0.05
        if low and self.landed_at is None:
            self.landed_at = (ball.x, ball.y)
            near = distance(ball.x, ball.y, tx, ty) <= self.params.landing_tolerance_m
            self.state = State.LANDED if near and self.max_z_m > self.system.robot.height_m else State.FAILED
            self.failed_now = self.state is State.FAILED
            if self.failed_now:
                self.failures += 1

    def _settle_on_ball(self, tx: float, ty: float) -> None:
        """Ball on the dribbler: pivot round the ball to face (tx, ty), the mouth pressed onto it."""
        ball, cmd = self.frame.ball, self.command
        h = angle_to(ball.x, ball.y, tx, ty)
        pressed_m = self.system.robot.front_distance_m + self.system.ball.radius_m - 0.005
        cmd.set_pose(*point_at(ball.x, ball.y, h, -pressed_m), h)
        cmd.dribble, cmd.max_speed_mps = True, 0.5

    def evaluate(self) -> bool:
        """Frustrated the frame a chip comes down wrong (hit the blocker, short), when pulling
        back has not made room twice over, and while aiming too long."""
        if self.failed_now:
            return False
        if self.state is State.PULL_BACK and self.pull_backs > 2:
            return False
        if self.state is State.AIM and self.holding_since_s is not None:
            return self.frame.time_s - self.holding_since_s < self.params.aim_timeout_s
        return True

    def update(self) -> None:
        if self.last_evaluation is not False or self.frustrated_for_s > 0.0:
            return
        p = self.params
        if self.failed_now:
            # It did not clear: chip higher next time.
            self.height_margin_m = min(self.margin() + p.height_margin_step_m, p.max_height_margin_m)
        elif self.state is State.PULL_BACK:
            # Pulling back this far does not make room (the blocker follows?): pull back further.
            self.pull_back_m = min(self.pull_m() * 1.5, 2.0)
            self.pull_backs = 0
        else:
            self.holding_since_s = self.frame.time_s  # aiming too long: start counting again

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The chip came down beyond the blocker within landing tolerance (+ ``tolerance`` m) of the target."""
        if self.landed_at is None or self.state is not State.LANDED:
            return False
        tx, ty = self.target
        return distance(*self.landed_at, tx, ty) <= self.params.landing_tolerance_m + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "height_margin_m": self.margin(),
            "pull_back_m": self.pull_m(),
            "chip_speed_mps": self.chip_speed_mps,
            "landing_m": self.landing_m,
            "max_z_m": self.max_z_m,
            "chips": self.chips,
            "failures": self.failures,
        }
