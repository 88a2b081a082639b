"""Move to ball: arrive at the ball with the mouth on it, facing a target.

A rolling ball is met where it will be by the time the robot gets there (up to
``max_lookahead_s`` ahead), so a ball rolling at the robot is not driven into and knocked away.

Its job ends at the walls: a ball so close to a wall that the robot's body cannot sit behind it
on the line to the target (the run-off is 0.3 m, the robot 0.18 m across) is pull_ball_off_wall's.
There ``is_valid`` is false and the robot waits beside the ball, clear of the wall, instead of
pushing into it; it goes on as soon as the ball is free again.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import (
    Skill,
    angle_diff,
    angle_to,
    clamp,
    clamp_point,
    distance,
    in_frame,
    param,
    point_at,
    point_segment_distance,
    rolled_position,
    time_to_reach,
)

ORBIT_BELOW_RAD = math.radians(150)  # orbit unless the ball is within this of straight behind
ORBIT_STEP_RAD = math.radians(60)


@dataclass(frozen=True)
class MoveToBallParams:
    behind_distance_m: float = param(
        doc="lines up this far behind the ball before the final approach", min=0.12, max=0.8, step=0.01
    )
    clearance_m: float = param(doc="keeps this far from the ball while going around it", min=0.05, max=0.5, step=0.01)
    approach_speed_mps: float = param(doc="top speed of the final approach", min=0.1, max=3.0, step=0.05)
    align_tolerance_deg: float = param(
        doc="heading error allowed before the final approach", min=1.0, max=45.0, step=1.0
    )
    lateral_tolerance_m: float = param(
        doc="off-line error allowed in the final approach", min=0.01, max=0.2, step=0.005
    )
    ball_lookahead_s: float = param(doc="aims where a moving ball will be this much later", min=0.0, max=1.0, step=0.05)
    max_lookahead_s: float = param(
        doc="a rolling ball is met where it rolls to while the robot gets there, up to this far ahead",
        min=0.0,
        max=3.0,
        step=0.05,
    )
    patience_s: float = param(doc="frustrated after this long without getting 2 cm closer", min=0.2, max=10.0, step=0.1)
    widen_step_m: float = param(
        doc="how much wider it goes around the ball after a frustration", min=0.0, max=0.3, step=0.01
    )
    wall_margin_m: float = param(
        doc="the robot's body keeps this far from the walls (closer: the ball is not this skill's)",
        min=0.0,
        max=0.2,
        step=0.005,
    )


class State(enum.Enum):
    GO_BEHIND = "go behind"
    APPROACH = "approach"
    ARRIVED = "arrived"
    WAIT = "wait"  # the ball is against a wall: not this skill's job, wait beside it


class MoveToBall(Skill):
    """Drive behind the ball on the line to the target, then onto it, mouth first."""

    Params = MoveToBallParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target: tuple[float, float] | None = None
        self.state = State.GO_BEHIND
        self.extra_clearance_m = 0.0
        self.distance_m = math.inf
        self.along_m = self.lateral_m = 0.0  # the robot in the ball's frame (x toward the target)

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: the point to face (default: the centre of their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def aim(self) -> tuple[float, float]:
        return self.target if self.target is not None else self.system.field.their_goal

    def inside_walls(self, x: float, y: float) -> bool:
        """A robot centred on (x, y) keeps wall_margin_m from every wall."""
        f, keep_m = self.system.field, self.system.robot.radius_m + self.params.wall_margin_m
        return abs(x) <= f.wall_x_m - keep_m and abs(y) <= f.wall_y_m - keep_m

    def room_behind(self, bx: float, by: float, ux: float, uy: float) -> float:
        """How far behind (bx, by), against the unit direction (ux, uy), a robot still keeps
        wall_margin_m from the walls (inf: nothing behind the ball within the field's run-off)."""
        f, keep_m = self.system.field, self.system.robot.radius_m + self.params.wall_margin_m
        room = math.inf
        for b, u, wall in ((bx, ux, f.wall_x_m - keep_m), (by, uy, f.wall_y_m - keep_m)):
            if u < 0.0:  # behind the ball is toward +: room up to the wall there
                room = min(room, (wall - b) / -u)
            elif u > 0.0:
                room = min(room, (wall + b) / u)
        return max(room, 0.0)

    def fits_behind_ball(self, tx: float, ty: float) -> bool:
        """The robot fits behind the ball, mouth on it, facing (tx, ty): no wall in the way.
        Composites that take the ball with this skill ask it for their own aim."""
        ball = self.frame.ball
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        return self.inside_walls(*point_at(ball.x, ball.y, angle_to(ball.x, ball.y, tx, ty), -contact))

    def is_valid(self) -> bool:
        """The robot fits behind the ball facing the target (the ball is not against a wall)."""
        return self.fits_behind_ball(*self.aim())

    def initialize(self) -> None:
        self.state = State.GO_BEHIND
        self.extra_clearance_m = 0.0
        self.best_m = math.inf
        self.best_at_s = 0.0
        self.distance_m = math.inf

    def ball_ahead(self) -> tuple[float, float]:
        """Where to meet the ball: a rolling ball where it will be by the time the robot gets
        there (at least ball_lookahead_s ahead, at most max_lookahead_s), so the robot does not
        drive into a ball coming at it nor trail one going away."""
        p, ball = self.params, self.frame.ball
        if ball.speed < 1e-6:
            return ball.x, ball.y  # a ball at rest is met where it lies
        decel = self.system.ball.rolling_deceleration_mps2
        ahead_s = p.ball_lookahead_s
        for _ in range(2):
            bx, by = rolled_position(ball.x, ball.y, ball.vx, ball.vy, ahead_s, decel)
            reach_s = time_to_reach(self.me, bx, by, self.system.robot, final_speed_mps=0.0)
            ahead_s = clamp(reach_s, p.ball_lookahead_s, max(p.max_lookahead_s, p.ball_lookahead_s))
        return rolled_position(ball.x, ball.y, ball.vx, ball.vy, ahead_s, decel)

    def execute(self) -> None:
        p, me = self.params, self.me
        rob = self.system.robot
        bx, by = self.ball_ahead()
        tx, ty = self.aim()
        facing = angle_to(bx, by, tx, ty)
        ux, uy = math.cos(facing), math.sin(facing)
        contact = rob.front_distance_m + self.system.ball.radius_m
        final_x, final_y = bx - ux * contact, by - uy * contact
        # Robot position in the ball's frame: along < 0 is behind the ball.
        along, lateral = in_frame(me.x, me.y, bx, by, ux, uy)
        self.distance_m = distance(me.x, me.y, final_x, final_y)
        self.along_m, self.lateral_m = along, lateral

        cmd = self.command
        cmd.dribble = False
        if not self.is_valid():
            self._wait_beside_ball()
            return
        if self.state is State.WAIT:
            self.state = State.GO_BEHIND
        if self.state is State.GO_BEHIND:
            lined_up = (
                along < -contact + 0.02
                and abs(lateral) < p.lateral_tolerance_m
                and abs(angle_diff(facing, me.heading)) < math.radians(p.align_tolerance_deg)
            )
            if lined_up:
                self.state = State.APPROACH
        elif abs(lateral) > 2 * p.lateral_tolerance_m or along > -contact + 0.04:
            self.state = State.GO_BEHIND
        if self.state is not State.GO_BEHIND:
            self.state = State.ARRIVED if self.is_finished() else State.APPROACH

        if self.state is State.GO_BEHIND:
            # Line up closer to the ball where a wall leaves no room behind it.
            behind = min(p.behind_distance_m + self.extra_clearance_m, self.room_behind(bx, by, ux, uy))
            gx, gy = bx - ux * behind, by - uy * behind
            touch_m = rob.radius_m + self.system.ball.radius_m  # robot and ball centres when they touch
            miss_m, _ = point_segment_distance(bx, by, me.x, me.y, gx, gy)
            phi = math.atan2(lateral, along)  # pi = straight behind the ball
            if miss_m < touch_m + 0.02 and abs(phi) < ORBIT_BELOW_RAD:
                # The straight way would hit the ball: orbit it, 60 degrees at a time.
                keep_off = touch_m + p.clearance_m + self.extra_clearance_m
                step = math.copysign(ORBIT_STEP_RAD, phi if phi != 0 else 1.0)
                nxt = phi + step if abs(phi + step) < math.pi else math.copysign(math.pi, phi)
                # The orbit point, turned from the ball's frame (x toward the target) to the field's.
                ca, sa = math.cos(nxt) * keep_off, math.sin(nxt) * keep_off
                gx, gy = bx + ux * ca - uy * sa, by + uy * ca + ux * sa
                f, keep_m = self.system.field, rob.radius_m + p.wall_margin_m
                gx, gy = clamp_point(gx, gy, f.wall_x_m - keep_m, f.wall_y_m - keep_m)
                self.debug.point(gx, gy, "orange")
            cmd.set_pose(gx, gy, facing)
            cmd.max_speed_mps = 0.0
            cmd.avoid_ball = True  # round the ball, and whatever navigation goes round with it
        else:
            cmd.set_pose(final_x, final_y, facing)
            cmd.max_speed_mps = p.approach_speed_mps
        self.debug.line(bx, by, tx, ty, "yellow")

    def _wait_beside_ball(self) -> None:
        """Stand off the ball on the robot's side of it, clear of the wall, facing it."""
        self.state = State.WAIT
        me, ball, cmd = self.me, self.frame.ball, self.command
        f, keep_m = self.system.field, self.system.robot.radius_m + self.params.wall_margin_m
        x, y = point_at(ball.x, ball.y, angle_to(ball.x, ball.y, me.x, me.y), self.params.behind_distance_m)
        x, y = clamp_point(x, y, f.wall_x_m - keep_m, f.wall_y_m - keep_m)
        cmd.set_pose(x, y, angle_to(x, y, ball.x, ball.y))
        cmd.max_speed_mps = 0.0
        cmd.avoid_ball = True
        self.best_m, self.best_at_s = math.inf, self.timer.elapsed_s()  # waiting is not being stuck

    def evaluate(self) -> bool:
        if self.is_finished() or self.state is State.WAIT:
            return True
        t = self.timer.elapsed_s()
        if self.distance_m < self.best_m - 0.02:
            self.best_m, self.best_at_s = self.distance_m, t
        return t - self.best_at_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is False:
            # Going straight does not work (blocked, or the ball keeps moving): go round wider.
            self.extra_clearance_m = min(self.extra_clearance_m + self.params.widen_step_m, 0.5)
            self.best_m, self.best_at_s = math.inf, self.timer.elapsed_s()

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Ball in the mouth and facing the target within the align tolerance."""
        if not self.has_ball(0.02 + tolerance):
            return False
        me, (tx, ty) = self.me, self.aim()
        facing = angle_to(me.x, me.y, tx, ty)
        return abs(angle_diff(facing, me.heading)) < math.radians(self.params.align_tolerance_deg)

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "distance_m": self.distance_m,
            "along_m": self.along_m,
            "lateral_m": self.lateral_m,
            "extra_clearance_m": self.extra_clearance_m,
        }
