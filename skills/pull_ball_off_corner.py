"""Pull ball off corner: recover a ball lying in a corner of the field walls.

After the 2002 system's PullBallOffCorner: go to a spot out from the corner on its diagonal,
facing into the corner, then go in with the dribbler on and work the ball out. The 2002 skill
did the working-out one way, spinning on the spot toward the field (``spin``). This one starts
by backing straight out along the diagonal with the ball (``straight``) and turns to face the
field once clear of both walls; when a pull loses the ball, ``update`` switches to the other
technique and pulls slower. Finished when the ball is held at least ``pull_inside_m`` inside
both field lines (the run-off behind the goal line is deeper in Division A than beside it).

Not valid for a ball that is not in a corner (or too fast): then it holds still, saying so,
instead of going for a ball that is some other skill's.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import BALL_ZONE_M, Skill, angle_diff, clamp, distance, param, passes_near, point_at, rolled_position


@dataclass(frozen=True)
class PullBallOffCornerParams:
    corner_threshold_m: float = param(
        doc="the ball centre this close to two walls is in their corner", min=0.05, max=0.8, step=0.01
    )
    ball_speed_threshold_mps: float = param(
        doc="the skill is for a ball slower than this", min=0.05, max=2.0, step=0.05
    )
    stand_off_m: float = param(
        # Inside navigation's ball zone: only a target that close to the ball may lie in the run-off.
        doc="lines up this far out from the ball (robot centre) before going in",
        min=0.15,
        max=BALL_ZONE_M - 0.01,
        step=0.01,
    )
    line_up_tolerance_m: float = param(doc="at the stand-off spot within this", min=0.01, max=0.2, step=0.005)
    line_up_tolerance_deg: float = param(doc="facing the ball within this before going in", min=1.0, max=30.0, step=1.0)
    creep_speed_mps: float = param(
        doc="speed of the last part of the approach, dribbler on", min=0.05, max=1.5, step=0.05
    )
    min_creep_speed_mps: float = param(doc="adaptation never slows the creep below this", min=0.05, max=1.5, step=0.05)
    hold_before_pull_s: float = param(doc="holds the ball this long before pulling", min=0.0, max=1.0, step=0.02)
    pull_inside_m: float = param(
        doc="finished with the ball centre this far inside both field lines", min=0.0, max=0.7, step=0.01
    )
    pull_overshoot_m: float = param(
        doc="aims the pull this much further out, to finish cleanly", min=0.0, max=0.5, step=0.01
    )
    pull_speed_mps: float = param(doc="top speed while pulling the ball out", min=0.1, max=2.0, step=0.05)
    min_pull_speed_mps: float = param(doc="adaptation never slows the pull below this", min=0.05, max=2.0, step=0.05)
    spin_step_deg: float = param(
        doc="spin technique: turns at most this far ahead of the heading each frame", min=1.0, max=45.0, step=1.0
    )
    slow_down_frac: float = param(
        doc="creep or pull speed is multiplied by this after a bump or a loss", min=0.3, max=1.0, step=0.05
    )
    bump_distance_m: float = param(
        doc="the ball pushed this far from where it lay is a bump", min=0.02, max=0.5, step=0.01
    )
    lost_ball_s: float = param(
        doc="the ball out of the mouth this long while pulling is lost", min=0.02, max=1.0, step=0.01
    )
    patience_s: float = param(
        doc="frustrated after this long without getting 5 cm closer to done", min=0.5, max=20.0, step=0.1
    )


class State(enum.Enum):
    GO_BEHIND = "go to stand-off"
    CREEP = "go in"
    HOLD = "hold"
    PULL = "pull"
    DONE = "done"


class Technique(enum.Enum):
    STRAIGHT = "straight"  # back out along the diagonal, then face the field
    SPIN = "spin"  # the 2002 way: turn toward the field with the ball first, then back out


class PullBallOffCorner(Skill):
    """Go into the corner on its diagonal, take the ball on the dribbler, work it out."""

    Params = PullBallOffCornerParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = State.GO_BEHIND
        self.technique = Technique.STRAIGHT
        self.creep_speed_mps: float | None = None
        self.pull_speed_mps: float | None = None
        self.bumps = 0
        self.losses = 0
        self.gap_x_m = self.gap_y_m = 0.0

    def creep_speed(self) -> float:
        return self.params.creep_speed_mps if self.creep_speed_mps is None else self.creep_speed_mps

    def pull_speed(self) -> float:
        return self.params.pull_speed_mps if self.pull_speed_mps is None else self.pull_speed_mps

    def corner(self) -> tuple[float, float, float, float]:
        """(sx, sy, gap to the end wall, gap to the side wall): the corner nearest the ball."""
        f, ball = self.system.field, self.frame.ball
        sx = 1.0 if ball.x >= 0 else -1.0
        sy = 1.0 if ball.y >= 0 else -1.0
        return sx, sy, f.wall_x_m - abs(ball.x), f.wall_y_m - abs(ball.y)

    def needed_gaps(self) -> tuple[float, float]:
        """How far from the end wall and the side wall the ball must be to be pulled out."""
        f, inside = self.system.field, self.params.pull_inside_m
        return f.goal_boundary_width_m + inside, f.boundary_width_m + inside

    def is_valid(self) -> bool:
        """A slow ball within corner_threshold_m of two walls (or one we are pulling out)."""
        if self.state in (State.PULL, State.DONE) and self.initialized and self.has_ball(0.03):
            return True
        _, _, gx, gy = self.corner()
        slow = self.frame.ball.speed <= self.params.ball_speed_threshold_mps or self.has_ball(0.03)
        return slow and max(gx, gy) < self.params.corner_threshold_m

    def initialize(self) -> None:
        self.state = State.GO_BEHIND
        self.held_since_s: float | None = None
        self.out_of_mouth_since_s: float | None = None
        self.ball_at_start: tuple[float, float, float, float, float] | None = None
        self.pull_from = (0.0, 0.0)
        self.bumped = self.lost = False
        self.best_m, self.best_at_s = math.inf, 0.0

    def execute(self) -> None:
        p, me, ball = self.params, self.me, self.frame.ball
        now = self.frame.time_s
        sx, sy, self.gap_x_m, self.gap_y_m = self.corner()
        if not self.is_valid():
            # Not a corner ball (or not any more): not ours. Hold still, dribbler off.
            self.command.hold(me.x, me.y, me.heading)
            return
        # Into the corner along its diagonal: (dx, dy) points out of it, into the field.
        dx, dy = -sx / math.sqrt(2), -sy / math.sqrt(2)
        h_in = math.atan2(-dy, -dx)
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        cmd = self.command
        in_mouth = self.has_ball(0.03)
        self.bumped = self.lost = False
        if in_mouth:
            self.out_of_mouth_since_s = None
        elif self.out_of_mouth_since_s is None:
            self.out_of_mouth_since_s = now

        if self.state is State.GO_BEHIND:
            gx, gy = ball.x + dx * p.stand_off_m, ball.y + dy * p.stand_off_m
            heading_err = abs(angle_diff(h_in, me.heading))
            if distance(me.x, me.y, gx, gy) < p.line_up_tolerance_m and heading_err < math.radians(
                p.line_up_tolerance_deg
            ):
                self.state = State.CREEP
                self.ball_at_start = (ball.x, ball.y, ball.vx, ball.vy, now)
            else:
                wx, wy = self._around_ball(gx, gy, dx, dy)
                cmd.set_pose(wx, wy, h_in)
                cmd.dribble = False
                cmd.max_speed_mps = 0.0 if distance(me.x, me.y, ball.x, ball.y) > 0.6 else 1.0
                self.debug.point(gx, gy, "orange")
        if self.state is State.CREEP:
            # Where the ball would be had we not touched it (it may be rolling along the wall).
            bx0, by0, vx0, vy0, t0 = self.ball_at_start or (ball.x, ball.y, 0.0, 0.0, now)
            ex, ey = rolled_position(bx0, by0, vx0, vy0, now - t0, self.system.ball.rolling_deceleration_mps2)
            if distance(ball.x, ball.y, ex, ey) > p.bump_distance_m and not in_mouth:
                self.bumped = True
                self.state = State.GO_BEHIND
                return
            cmd.set_pose(*point_at(ball.x, ball.y, h_in, -contact), h_in)
            cmd.dribble = True
            cmd.max_speed_mps = self.creep_speed()
            if in_mouth:
                self.state = State.HOLD
                self.held_since_s = now
        if self.state is State.HOLD:
            cmd.dribble = True
            cmd.set_pose(*point_at(ball.x, ball.y, h_in, -contact), h_in)
            cmd.max_speed_mps = self.creep_speed()
            if not in_mouth and now - self.out_of_mouth_since_s >= p.lost_ball_s:
                self.state = State.CREEP
            elif self.held_since_s is not None and now - self.held_since_s >= p.hold_before_pull_s:
                self.state = State.PULL
                self.pull_from = (ball.x, ball.y)
        if self.state in (State.PULL, State.DONE):
            if not in_mouth and now - self.out_of_mouth_since_s >= p.lost_ball_s:
                self.lost = True
                self.state = State.GO_BEHIND
                return
            self._pull(sx, sy, dx, dy, contact)

    def _pull(self, sx: float, sy: float, dx: float, dy: float, contact: float) -> None:
        p, me, cmd = self.params, self.me, self.command
        f = self.system.field
        cmd.dribble = True
        if self.is_finished():
            self.state = State.DONE
            cmd.set_pose(me.x, me.y, me.heading)
            cmd.max_speed_mps = 0.0
            return
        self.state = State.PULL
        # The ball's goal: pull_inside_m (and a bit) inside both field lines.
        inside = p.pull_inside_m + p.pull_overshoot_m
        px, py = sx * (f.half_length_m - inside), sy * (f.half_width_m - inside)
        # Face the field once out: along the end wall toward the middle of the field.
        face_field = math.atan2(-sy, 0.0)
        need_x, need_y = self.needed_gaps()
        clear = min(self.gap_x_m / need_x, self.gap_y_m / need_y) >= 0.6
        step = math.radians(p.spin_step_deg)
        if self.technique is Technique.SPIN or clear:
            h = me.heading + clamp(angle_diff(face_field, me.heading), -step, step)
        else:
            h = math.atan2(-dy, -dx)  # keep facing into the corner while backing out
        if self.technique is Technique.SPIN and not clear:
            # Spin on the spot (the ball swings along the end wall, out of the corner), then back out.
            ball = self.frame.ball
            mx, my = point_at(ball.x, ball.y, h, -contact)
            cmd.set_pose(mx + dx * 0.01, my + dy * 0.01, h)
        else:
            cmd.set_pose(*point_at(px, py, h, -contact), h)
        cmd.max_speed_mps = self.pull_speed()
        self.debug.point(px, py, "green")

    def _around_ball(self, gx: float, gy: float, dx: float, dy: float) -> tuple[float, float]:
        """Go to (gx, gy), but by a spot further out of the corner if the straight way hits the ball."""
        me, ball, rob = self.me, self.frame.ball, self.system.robot
        if passes_near(me.x, me.y, gx, gy, ball.x, ball.y, rob.radius_m + self.system.ball.radius_m + 0.08):
            out = self.params.stand_off_m + 0.15
            return ball.x + dx * out, ball.y + dy * out
        return gx, gy

    def evaluate(self) -> bool:
        """Frustrated when the ball was bumped away or lost, or no progress for patience_s."""
        if self.bumped or self.lost:
            return False
        if self.state is State.DONE:
            return True
        me, ball = self.me, self.frame.ball
        need_x, need_y = self.needed_gaps()
        short = max(need_x - self.gap_x_m, need_y - self.gap_y_m, 0.0)
        remaining = distance(me.x, me.y, ball.x, ball.y) + short
        t = self.timer.elapsed_s()
        if remaining < self.best_m - 0.05:
            self.best_m, self.best_at_s = remaining, t
        return t - self.best_at_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.bumped:
            self.bumps += 1
            self.creep_speed_mps = max(self.creep_speed() * p.slow_down_frac, p.min_creep_speed_mps)
        elif self.lost or self.frustrated_for_s == 0.0:
            # This way of working it out is not working: the other technique, and slower.
            if self.lost:
                self.losses += 1
            self.technique = Technique.SPIN if self.technique is Technique.STRAIGHT else Technique.STRAIGHT
            self.pull_speed_mps = max(self.pull_speed() * p.slow_down_frac, p.min_pull_speed_mps)
            self.best_m, self.best_at_s = math.inf, self.timer.elapsed_s()

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball held, its centre at least pull_inside_m - ``tolerance`` inside both field lines."""
        _, _, gx, gy = self.corner()
        need_x, need_y = self.needed_gaps()
        return self.has_ball(0.03) and gx >= need_x - tolerance and gy >= need_y - tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "gap_end_wall_m": self.gap_x_m,
            "gap_side_wall_m": self.gap_y_m,
            "technique": self.technique.value,
            "creep_speed_mps": self.creep_speed(),
            "pull_speed_mps": self.pull_speed(),
            "bumps": self.bumps,
            "losses": self.losses,
        }
