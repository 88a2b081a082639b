"""Dribble point: take the ball and carry it with the dribbler to a point.

A ball lying so close to a wall that the robot cannot get behind it facing the point is not
this skill's (pull_ball_off_wall's first): ``is_valid`` is false and the robot waits beside it
(move_to_ball's wait) until it is free. Navigation takes the carry round robots in the way.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, distance, param, point_at


@dataclass(frozen=True)
class DribblePointParams:
    carry_speed_mps: float = param(doc="top speed while carrying the ball", min=0.1, max=3.0, step=0.05)
    min_carry_speed_mps: float = param(doc="carry speed never adapts below this", min=0.05, max=3.0, step=0.05)
    slow_down_frac: float = param(
        doc="carry speed is multiplied by this after losing the ball", min=0.3, max=1.0, step=0.05
    )
    arrive_distance_m: float = param(doc="the ball this close to the point is there", min=0.01, max=0.5, step=0.01)
    lost_ball_s: float = param(doc="the ball out of the mouth this long is lost", min=0.02, max=1.0, step=0.01)
    patience_s: float = param(
        doc="frustrated after this long carrying without getting 5 cm closer", min=0.2, max=10.0, step=0.1
    )


class State(enum.Enum):
    GET_BALL = "get ball"
    CARRY = "carry"
    ARRIVED = "arrived"


class DribblePoint(Skill):
    """Collect the ball facing the point, then carry it there on the dribbler."""

    Params = DribblePointParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target = (0.0, 0.0)
        self.carry_speed_mps: float | None = None  # adapted; None = the param's
        self.losses = 0
        self.state = State.GET_BALL
        self.remaining_m = math.inf

    def configure(self, *, target: tuple[float, float] | list[float]) -> None:
        """``target``: where the ball must end up."""
        self.target = (float(target[0]), float(target[1]))

    def speed_mps(self) -> float:
        return self.params.carry_speed_mps if self.carry_speed_mps is None else self.carry_speed_mps

    def is_valid(self) -> bool:
        """Not while the ball lies against a wall, where the robot cannot get behind it facing
        the target (move_to_ball waits beside it); always once the ball is in the mouth."""
        if self.state is not State.GET_BALL or self.has_ball(0.03):
            return True
        return self.skill_set.get_skill("move_to_ball").fits_behind_ball(*self.target)

    def initialize(self) -> None:
        self.state = State.GET_BALL
        self.out_of_mouth_since_s: float | None = None
        self.lost = False
        self.best_m = math.inf
        self.best_at_s = 0.0

    def execute(self) -> None:
        me, ball = self.me, self.frame.ball
        tx, ty = self.target
        self.remaining_m = distance(tx, ty, ball.x, ball.y)
        in_mouth = self.has_ball(0.03)
        now = self.frame.time_s
        self.lost = False
        if in_mouth:
            self.out_of_mouth_since_s = None
        elif self.out_of_mouth_since_s is None:
            self.out_of_mouth_since_s = now
        if (
            self.state is not State.GET_BALL
            and not in_mouth
            and now - self.out_of_mouth_since_s >= self.params.lost_ball_s
        ):
            self.lost = True
            self.state = State.GET_BALL
        if self.state is State.GET_BALL:
            move_to_ball = self.skill_set.get_skill("move_to_ball")
            if self.remaining_m > self.params.arrive_distance_m:
                move_to_ball.configure(target=self.target)
            else:
                move_to_ball.configure(target=None)
            move_to_ball.run()
            if move_to_ball.is_finished(0.01):
                self.state = State.CARRY
                self.best_m, self.best_at_s = self.remaining_m, self.timer.elapsed_s()
            else:
                return
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        cmd = self.command
        cmd.dribble = True
        if self.remaining_m <= self.params.arrive_distance_m:
            self.state = State.ARRIVED
            # Stop with the ball on the point, keeping the heading we came in with.
            cmd.set_pose(*point_at(tx, ty, me.heading, -contact), me.heading)
            cmd.max_speed_mps = 0.5
            return
        self.state = State.CARRY
        h = angle_to(me.x, me.y, tx, ty)
        cmd.set_pose(*point_at(tx, ty, h, -contact), h)
        cmd.max_speed_mps = self.speed_mps()
        self.debug.line(ball.x, ball.y, tx, ty, "green")

    def evaluate(self) -> bool:
        """Frustrated when the ball was lost, or the carry makes no progress."""
        if self.lost:
            return False
        if self.state is not State.CARRY:
            return True
        t = self.timer.elapsed_s()
        if self.remaining_m < self.best_m - 0.05:
            self.best_m, self.best_at_s = self.remaining_m, t
        return t - self.best_at_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is False and self.lost:
            # Lost it while carrying: carry slower from now on.
            p = self.params
            self.losses += 1
            self.carry_speed_mps = max(self.speed_mps() * p.slow_down_frac, p.min_carry_speed_mps)
        elif self.last_evaluation is False:
            self.best_m, self.best_at_s = self.remaining_m, self.timer.elapsed_s()

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball is on the point (within arrive distance + ``tolerance`` m), in the mouth."""
        return self.remaining_m <= self.params.arrive_distance_m + tolerance and self.has_ball(0.03)

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {"remaining_m": self.remaining_m, "carry_speed_mps": self.speed_mps(), "losses": self.losses}
