"""Pull ball off wall: recover a ball lying against a field wall and bring it back into play.

After the 2002 system's PullBallOffWall. The robot cannot get between the ball and the wall, so
it comes at the ball slantwise, along the wall: from our side on a touch-line wall (so that it
ends up facing upfield), from the corner side on an end wall (so that it ends up facing the
middle). It lines up at a stand-off spot, creeps in with the dribbler on, and once it has held
the ball a moment it backs off the wall with it, turning to face the way it came along the wall
and into the field. A ball in a corner is the corner skill's: this one hands over to
``pull_ball_off_corner``, as the 2002 skill did.

If the robot bumps the ball away instead of catching it, it comes in squarer to the wall and
slower next time; if it loses the ball while pulling, it pulls slower. If an opponent stands on
the preferred side, it comes from the other one.

A fast ball (intercept_ball's) or one in our defense area is not its job: ``is_valid`` says so
and the robot holds still rather than chasing the ball along the wall.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import BALL_ZONE_M, Skill, angle_diff, clamp, distance, param, passes_near, point_at, rolled_position


@dataclass(frozen=True)
class PullBallOffWallParams:
    wall_threshold_m: float = param(doc="the ball centre this close to a wall is on it", min=0.05, max=0.6, step=0.01)
    ball_speed_threshold_mps: float = param(
        doc="the skill is for a ball slower than this", min=0.05, max=2.0, step=0.05
    )
    approach_angle_deg: float = param(
        doc="approach heading, from square on to the wall toward along it", min=0.0, max=42.0, step=1.0
    )
    min_approach_angle_deg: float = param(
        doc="adaptation never squares the approach below this", min=0.0, max=42.0, step=1.0
    )
    angle_step_deg: float = param(
        doc="approach angle taken off after bumping the ball away", min=0.0, max=20.0, step=1.0
    )
    stand_off_m: float = param(
        # Inside navigation's ball zone: only a target that close to the ball may lie in the run-off.
        doc="lines up this far from the ball (robot centre) before creeping in",
        min=0.15,
        max=BALL_ZONE_M - 0.01,
        step=0.01,
    )
    line_up_tolerance_m: float = param(doc="at the stand-off spot within this", min=0.01, max=0.2, step=0.005)
    line_up_tolerance_deg: float = param(
        doc="facing the ball within this before creeping in", min=1.0, max=30.0, step=1.0
    )
    creep_speed_mps: float = param(
        doc="speed of the last part of the approach, dribbler on", min=0.05, max=1.5, step=0.05
    )
    min_creep_speed_mps: float = param(doc="adaptation never slows the creep below this", min=0.05, max=1.5, step=0.05)
    hold_before_pull_s: float = param(doc="holds the ball this long before pulling", min=0.0, max=1.0, step=0.02)
    pull_inside_m: float = param(
        doc="pulls until the ball centre is this far inside the field line", min=0.0, max=0.7, step=0.01
    )
    pull_overshoot_m: float = param(
        doc="aims the pull this much further out, to finish cleanly", min=0.0, max=0.5, step=0.01
    )
    pull_speed_mps: float = param(doc="top speed while pulling the ball off", min=0.1, max=2.0, step=0.05)
    min_pull_speed_mps: float = param(doc="adaptation never slows the pull below this", min=0.05, max=2.0, step=0.05)
    pull_turn_deg: float = param(
        doc="ends the pull facing this far from along the wall into the field", min=0.0, max=90.0, step=1.0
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
    CREEP = "creep in"
    HOLD = "hold"
    PULL = "pull"
    DONE = "done"
    CORNER = "corner"  # handed over to pull_ball_off_corner


@dataclass(frozen=True, slots=True)
class Wall:
    """The wall nearest the ball: inward normal (nx, ny), tangent (tx, ty), and the ball's gap to it."""

    nx: float
    ny: float
    tx: float
    ty: float
    gap_m: float  # ball centre to the wall plane
    side: bool  # a touch-line (side) wall rather than an end wall


def nearest_wall(x: float, y: float, wall_x: float, wall_y: float) -> Wall:
    """The wall nearest (x, y); the tangent points toward +x on side walls, toward y = 0 on end walls."""
    gaps = [
        (wall_y - y, 0.0, -1.0, True),
        (y + wall_y, 0.0, 1.0, True),
        (wall_x - x, -1.0, 0.0, False),
        (x + wall_x, 1.0, 0.0, False),
    ]
    gap, nx, ny, side = min(gaps)
    if side:
        tx, ty = 1.0, 0.0
    else:
        tx, ty = 0.0, -1.0 if y > 0 else 1.0
    return Wall(nx, ny, tx, ty, gap, side)


class PullBallOffWall(Skill):
    """Come at a ball on the wall slantwise, take it on the dribbler, back it off the wall."""

    Params = PullBallOffWallParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = State.GO_BEHIND
        # Adapted values; None = the param's.
        self.approach_angle_deg: float | None = None
        self.creep_speed_mps: float | None = None
        self.pull_speed_mps: float | None = None
        self.bumps = 0
        self.losses = 0
        self.from_side = 1.0  # +1: along the wall tangent's way; -1: the other way
        self.gap_m = 0.0

    def angle_deg(self) -> float:
        return self.params.approach_angle_deg if self.approach_angle_deg is None else self.approach_angle_deg

    def creep_speed(self) -> float:
        return self.params.creep_speed_mps if self.creep_speed_mps is None else self.creep_speed_mps

    def pull_speed(self) -> float:
        return self.params.pull_speed_mps if self.pull_speed_mps is None else self.pull_speed_mps

    def wall(self) -> Wall:
        f, ball = self.system.field, self.frame.ball
        return nearest_wall(ball.x, ball.y, f.wall_x_m, f.wall_y_m)

    def needed_gap_m(self, wall: Wall) -> float:
        """How far from ``wall`` the ball must be to be back in the field (deeper behind a goal line in A)."""
        f = self.system.field
        run_off_m = f.boundary_width_m if wall.side else f.goal_boundary_width_m
        return run_off_m + self.params.pull_inside_m

    def is_valid(self) -> bool:
        """A slow ball on a wall, outside our defense area (never pull the ball about there)."""
        ball, f = self.frame.ball, self.system.field
        if f.in_defense_area(ball.x, ball.y, ours=True, margin_m=0.1):
            return False
        if self.skill_set.get_skill("pull_ball_off_corner").is_valid():
            return True
        if ball.speed > self.params.ball_speed_threshold_mps and not self.has_ball(0.03):
            return False
        pulling = self.initialized and self.state in (State.PULL, State.DONE)
        return self.wall().gap_m < self.params.wall_threshold_m or pulling

    def initialize(self) -> None:
        self.state = State.GO_BEHIND
        self.held_since_s: float | None = None
        self.out_of_mouth_since_s: float | None = None
        self.ball_at_start: tuple[float, float, float, float, float] | None = None
        self.pull_wall: Wall | None = None
        self.pull_from: tuple[float, float] = (0.0, 0.0)
        self.bumped = self.lost = False
        self.best_m, self.best_at_s = math.inf, 0.0
        self.side_chosen = False

    def _approach_heading(self, wall: Wall, side: float) -> float:
        """Heading into the wall, turned approach_angle_deg toward along it (from ``side``)."""
        a = math.radians(self.angle_deg())
        hx = -wall.nx * math.cos(a) + side * wall.tx * math.sin(a)
        hy = -wall.ny * math.cos(a) + side * wall.ty * math.sin(a)
        return math.atan2(hy, hx)

    def _side_blocked(self, wall: Wall, side: float) -> bool:
        """Would the stand-off spot on this side be outside the walls or next to another robot?"""
        ball, f, rob = self.frame.ball, self.system.field, self.system.robot
        sx, sy = point_at(ball.x, ball.y, self._approach_heading(wall, side), -self.params.stand_off_m)
        if abs(sx) > f.wall_x_m - rob.radius_m or abs(sy) > f.wall_y_m - rob.radius_m:
            return True
        others = [*self.frame.theirs.values(), *(r for r in self.frame.ours.values() if r.robot_id != self.robot_id)]
        return any(distance(r.x, r.y, sx, sy) < 2 * rob.radius_m + 0.1 for r in others)

    def execute(self) -> None:
        p, me, ball = self.params, self.me, self.frame.ball
        now = self.frame.time_s
        if not self.is_valid():
            # Not a wall ball of ours: hold still, dribbler off, and let another skill have it.
            self.command.hold(me.x, me.y, me.heading)
            return
        corner = self.skill_set.get_skill("pull_ball_off_corner")
        if self.state is not State.PULL and self.state is not State.DONE and corner.is_valid():
            self.state = State.CORNER
            corner.run()
            return
        if self.state is State.CORNER:
            self.state = State.GO_BEHIND
        wall = self.wall()
        self.gap_m = wall.gap_m
        cmd = self.command
        rob = self.system.robot
        contact = rob.front_distance_m + self.system.ball.radius_m
        in_mouth = self.has_ball(0.03)
        self.bumped = self.lost = False
        if in_mouth:
            self.out_of_mouth_since_s = None
        elif self.out_of_mouth_since_s is None:
            self.out_of_mouth_since_s = now

        if self.state in (State.GO_BEHIND, State.CREEP, State.HOLD):
            if not self.side_chosen:
                # Our side on a touch-line wall (ending up facing upfield); the corner side on an
                # end wall (ending up facing the middle); the other side if that one is taken.
                self.from_side = 1.0
                if self._side_blocked(wall, 1.0) and not self._side_blocked(wall, -1.0):
                    self.from_side = -1.0
                self.side_chosen = True
            h = self._approach_heading(wall, self.from_side)
            if self.state is State.GO_BEHIND:
                self.ball_at_start = None
                sx, sy = point_at(ball.x, ball.y, h, -p.stand_off_m)
                heading_err = abs(angle_diff(h, me.heading))
                if distance(me.x, me.y, sx, sy) < p.line_up_tolerance_m and heading_err < math.radians(
                    p.line_up_tolerance_deg
                ):
                    self.state = State.CREEP
                    self.ball_at_start = (ball.x, ball.y, ball.vx, ball.vy, now)
                else:
                    gx, gy = self._around_ball(sx, sy, wall)
                    cmd.set_pose(gx, gy, h)
                    cmd.dribble = False
                    cmd.max_speed_mps = 0.0 if distance(me.x, me.y, ball.x, ball.y) > 0.6 else 1.0
                    self.debug.point(sx, sy, "orange")
            if self.state is State.CREEP:
                # Where the ball would be had we not touched it (it may be rolling along the wall).
                bx0, by0, vx0, vy0, t0 = self.ball_at_start or (ball.x, ball.y, 0.0, 0.0, now)
                ex, ey = rolled_position(bx0, by0, vx0, vy0, now - t0, self.system.ball.rolling_deceleration_mps2)
                if distance(ball.x, ball.y, ex, ey) > p.bump_distance_m and not in_mouth:
                    # Knocked it away instead of catching it.
                    self.bumped = True
                    self.state = State.GO_BEHIND
                    self.side_chosen = False
                    return
                cmd.set_pose(*point_at(ball.x, ball.y, h, -contact), h)
                cmd.dribble = True
                cmd.max_speed_mps = self.creep_speed()
                if in_mouth:
                    self.state = State.HOLD
                    self.held_since_s = now
            if self.state is State.HOLD:
                cmd.dribble = True
                cmd.set_pose(*point_at(ball.x, ball.y, h, -contact), h)
                cmd.max_speed_mps = self.creep_speed()
                if not in_mouth and now - self.out_of_mouth_since_s >= p.lost_ball_s:
                    self.state = State.CREEP
                elif self.held_since_s is not None and now - self.held_since_s >= p.hold_before_pull_s:
                    self.state = State.PULL
                    self.pull_wall = wall
                    self.pull_from = (ball.x, ball.y)

        if self.state in (State.PULL, State.DONE):
            if not in_mouth and now - self.out_of_mouth_since_s >= p.lost_ball_s:
                self.lost = True
                self.state = State.GO_BEHIND
                self.side_chosen = False
                return
            w = self.pull_wall or wall
            # Where the ball goes: straight out from where it lay, to pull_inside_m (and a bit) inside the line.
            side = self.from_side
            bx0, by0 = self.pull_from
            out_m = self.needed_gap_m(w) + p.pull_overshoot_m - w.gap_m
            px, py = bx0 + w.nx * out_m, by0 + w.ny * out_m
            turn = math.radians(p.pull_turn_deg)
            fx = side * w.tx * math.cos(turn) + w.nx * math.sin(turn)
            fy = side * w.ty * math.cos(turn) + w.ny * math.sin(turn)
            final_h = math.atan2(fy, fx)
            if self.is_finished():
                self.state = State.DONE
                cmd.set_pose(me.x, me.y, me.heading)
                cmd.max_speed_mps = 0.0
            else:
                self.state = State.PULL
                # Turn no faster than the ball can follow: aim at most 20 degrees past the heading.
                h = me.heading + clamp(angle_diff(final_h, me.heading), -math.radians(20), math.radians(20))
                cmd.set_pose(*point_at(px, py, h, -contact), h)
                cmd.max_speed_mps = self.pull_speed()
            cmd.dribble = True
            self.debug.point(px, py, "green")

    def _around_ball(self, sx: float, sy: float, wall: Wall) -> tuple[float, float]:
        """Go to (sx, sy), but round the field side of the ball if the straight way would hit it."""
        me, ball, rob = self.me, self.frame.ball, self.system.robot
        if passes_near(me.x, me.y, sx, sy, ball.x, ball.y, rob.radius_m + self.system.ball.radius_m + 0.08):
            out = self.params.stand_off_m + 0.1
            return ball.x + wall.nx * out, ball.y + wall.ny * out
        return sx, sy

    def evaluate(self) -> bool:
        """Frustrated when the ball was bumped away or lost, or no progress for patience_s."""
        if self.bumped or self.lost:
            return False
        if self.state in (State.DONE, State.CORNER):
            return True
        me, ball = self.me, self.frame.ball
        # Progress: closer to the ball until we have it, then further from the wall.
        remaining = distance(me.x, me.y, ball.x, ball.y) + max(self.needed_gap_m(self.wall()) - self.gap_m, 0.0)
        t = self.timer.elapsed_s()
        if remaining < self.best_m - 0.05:
            self.best_m, self.best_at_s = remaining, t
        return t - self.best_at_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.bumped:
            # Glanced off it: come in squarer to the wall, and slower.
            self.bumps += 1
            self.approach_angle_deg = max(self.angle_deg() - p.angle_step_deg, p.min_approach_angle_deg)
            self.creep_speed_mps = max(self.creep_speed() * p.slow_down_frac, p.min_creep_speed_mps)
        elif self.lost:
            # Lost it pulling: pull slower.
            self.losses += 1
            self.pull_speed_mps = max(self.pull_speed() * p.slow_down_frac, p.min_pull_speed_mps)
        elif self.frustrated_for_s == 0.0:
            # Stuck (blocked stand-off spot, a robot in the way): try the other side.
            self.from_side = -self.from_side
            self.side_chosen = True
            self.state = State.GO_BEHIND
            self.best_m, self.best_at_s = math.inf, self.timer.elapsed_s()

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball held in the mouth, its centre at least pull_inside_m - ``tolerance`` inside the field line."""
        wall = self.wall()
        return self.has_ball(0.03) and wall.gap_m >= self.needed_gap_m(wall) - tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "wall_gap_m": self.gap_m,
            "approach_angle_deg": self.angle_deg(),
            "creep_speed_mps": self.creep_speed(),
            "pull_speed_mps": self.pull_speed(),
            "from_side": self.from_side,
            "bumps": self.bumps,
            "losses": self.losses,
        }
