"""Shot block: the goalie stays on the shot line, between the ball and our goal.

After the 2002 system's ShotBlockSkill: it takes the shot line from the ball to the middle of
the open goal (the bisector of the angle the posts make, seen from the ball) and stands on it,
``depth_m`` in front of the goal line, inside our defense area, facing the ball. When a shot
comes it steps onto the ball's path where it crosses its line; when the ball is too fast for
that (it would arrive before the goalie, moving at its composed guard speed) it runs ``dive``.

``evaluate`` is frustrated when a shot got past its line, or when it stays out of position too
long; ``update`` then stands further off the goal line (covering more of the goal) and looks
further ahead at a rolling ball.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from dataclasses import dataclass

from workbench.api import (
    Skill,
    angle_to,
    clamp,
    distance,
    goal_bisector,
    goalie_box,
    in_frame,
    line_crossing_y,
    param,
    time_to_reach,
)


@dataclass(frozen=True)
class ShotBlockParams:
    depth_m: float = param(
        doc="stands this far in front of the goal line, on the shot line", min=0.1, max=0.85, step=0.01
    )
    depth_step_m: float = param(doc="stands this much further out after a shot got past", min=0.0, max=0.3, step=0.01)
    max_depth_m: float = param(doc="the adapted depth never grows past this", min=0.1, max=0.85, step=0.01)
    lead_time_s: float = param(doc="guards where a rolling ball will be this much later", min=0.0, max=1.0, step=0.02)
    lead_time_step_s: float = param(doc="lead time added after each frustration", min=0.0, max=0.5, step=0.01)
    max_lead_time_s: float = param(doc="the adapted lead time never grows past this", min=0.0, max=1.5, step=0.05)
    guard_speed_mps: float = param(
        doc="top speed while guarding and blocking (dive uses the robot's limit)", min=0.3, max=3.0, step=0.1
    )
    approach_decel_mps2: float = param(
        doc="brakes for the guard point as if it could only decelerate this hard (absorbs vision delay)",
        min=0.5,
        max=6.0,
        step=0.1,
    )
    dive_slack_s: float = param(
        doc="dives when the block point cannot be reached this long before the ball", min=0.0, max=0.5, step=0.01
    )
    read_shooter_frac: float = param(
        doc="how much it trusts an opponent at the ball: 0 guards the bisector, 1 the line it faces",
        min=0.0,
        max=1.0,
        step=0.05,
    )
    post_margin_m: float = param(
        doc="keeps the guard point this far inside the posts' line", min=0.0, max=0.4, step=0.01
    )
    wall_margin_m: float = param(
        doc="keeps the robot's centre this far inside the defense area's edges", min=0.0, max=0.3, step=0.01
    )
    out_of_position_m: float = param(
        doc="this far from the guard point is out of position", min=0.02, max=1.0, step=0.01
    )
    patience_s: float = param(doc="frustrated after being out of position this long", min=0.1, max=5.0, step=0.1)


class State(enum.Enum):
    GUARD = "guard"  # no shot: on the shot line, depth_m off the goal line
    BLOCK = "block"  # a shot: step onto its path where it crosses the guard line
    DIVE = "dive"  # a shot too fast to step into: the dive skill runs


class ShotBlock(Skill):
    """Goalie: on the line from the ball to the middle of our goal, inside the defense area."""

    Params = ShotBlockParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = State.GUARD
        self.depth_m: float | None = None  # adapted; None = the param's
        self.lead_time_s: float | None = None
        self.shots_past = 0
        self.target_x, self.target_y = self.system.field.our_goal
        self.off_target_m = 0.0

    def current_depth_m(self) -> float:
        return self.params.depth_m if self.depth_m is None else self.depth_m

    def current_lead_time_s(self) -> float:
        return self.params.lead_time_s if self.lead_time_s is None else self.lead_time_s

    def is_valid(self) -> bool:
        return self.frame.ball.seen or self.frame.ball.speed > 0

    def initialize(self) -> None:
        self.state = State.GUARD
        self.out_since_s: float | None = None
        self.shot_past = False
        self.shot_counted = False

    # ----- geometry ----------------------------------------------------------------------

    def _area(self) -> tuple[float, float, float]:
        """x range and |y| bound the robot's centre keeps to (our defense area, shrunk)."""
        return goalie_box(
            self.system.field, robot_radius_m=self.system.robot.radius_m, margin_m=self.params.wall_margin_m
        )

    def guard_point(self, bx: float, by: float) -> tuple[float, float]:
        """On the bisector of the posts seen from (bx, by), depth_m off the goal line."""
        f = self.system.field
        gx, half = -f.half_length_m, f.goal_width_m / 2
        bisector, _ = goal_bisector(bx, by, gx, half)
        ux, uy = math.cos(bisector), math.sin(bisector)
        # Where the bisector meets the goal line (the aim point), then back toward the ball.
        ay = line_crossing_y(bx, by, ux, uy, gx) if abs(ux) > 1e-6 else by
        shooter_y = self.shooter_aim_y()
        if shooter_y is not None:
            ay += self.params.read_shooter_frac * (shooter_y - ay)
        ay = clamp(ay, -half + self.params.post_margin_m, half - self.params.post_margin_m)
        to_ball = distance(bx, by, gx, ay)
        depth = min(self.current_depth_m(), max(to_ball - 0.25, 0.0))
        dx, dy = (bx - gx) / to_ball, (by - ay) / to_ball
        x, y = gx + dx * depth, ay + dy * depth
        x_lo, x_hi, y_max = self._area()
        return clamp(x, x_lo, x_hi), clamp(y, -y_max, y_max)

    def shooter_aim_y(self) -> float | None:
        """Where on our goal line an opponent with the ball at its front is facing, if one is."""
        ball, rob, f = self.frame.ball, self.system.robot, self.system.field
        reach = rob.front_distance_m + self.system.ball.radius_m + 0.04
        for opp in self.frame.theirs.values():
            c, s = math.cos(opp.heading), math.sin(opp.heading)
            ahead, left = in_frame(ball.x, ball.y, opp.x, opp.y, c, s)
            if 0.0 < ahead <= reach and abs(left) <= rob.mouth_half_width_m and c < -1e-3:
                y = ball.y + s / c * (-f.half_length_m - ball.x)
                if abs(y) <= f.goal_width_m / 2 + 0.3:
                    return y
        return None

    # ----- hooks -------------------------------------------------------------------------

    def execute(self) -> None:
        p, me, ball, cmd = self.params, self.me, self.frame.ball, self.command
        dive = self.skill_set.get_skill("dive")
        shot = dive.shot()
        cmd.dribble = False
        face_ball = angle_to(me.x, me.y, ball.x, ball.y)
        if shot is None:
            self.state, self.shot_past, self.shot_counted = State.GUARD, False, False
            lead = self.current_lead_time_s()
            tx, ty = self.guard_point(ball.x + ball.vx * lead, ball.y + ball.vy * lead)
            self.target_x, self.target_y = tx, ty
            self.off_target_m = distance(tx, ty, me.x, me.y)
            cmd.set_pose(tx, ty, face_ball)
            cmd.max_speed_mps = max(
                min(p.guard_speed_mps, math.sqrt(2 * p.approach_decel_mps2 * self.off_target_m)), 0.1
            )
            self.debug.line(ball.x, ball.y, tx, ty, "yellow")
            return
        self.off_target_m = 0.0
        _, ux, uy = shot
        # Past its line and not touched: the shot beat the goalie.
        if ball.x < me.x - self.system.robot.radius_m and not self.shot_counted:
            self.shot_past = True
        if self.state is State.GUARD:
            # Where the ball crosses the goalie's line, and can it get there composed?
            x_lo, x_hi, y_max = self._area()
            x = clamp(me.x, x_lo, x_hi)
            s = max((x - ball.x) / ux, 0.0)
            y = clamp(ball.y + uy * s, -y_max, y_max)
            composed = dataclasses.replace(self.system.robot, max_speed_mps=p.guard_speed_mps)
            slack = dive.ball_time_s(s) - time_to_reach(me, x, y, composed)
            self.state = State.BLOCK if slack >= p.dive_slack_s else State.DIVE
            self.target_x, self.target_y = x, y
            if self.state is State.DIVE:
                dive.configure(line_x_m=x)
        if self.state is State.DIVE:
            dive.run()
            self.target_x, self.target_y = dive.block_x, dive.block_y
            return
        x = self.target_x
        s = max((x - ball.x) / ux, 0.0)
        x_lo, x_hi, y_max = self._area()
        self.target_y = clamp(ball.y + uy * s, -y_max, y_max)
        cmd.set_pose(x, self.target_y, math.atan2(-uy, -ux))
        cmd.max_speed_mps = p.guard_speed_mps
        self.debug.line(ball.x, ball.y, x, self.target_y, "red")

    def evaluate(self) -> bool:
        """Frustrated when a shot got past its line, or out of position for too long."""
        if self.shot_past and not self.shot_counted:
            return False
        if self.state is not State.GUARD or self.off_target_m <= self.params.out_of_position_m:
            self.out_since_s = None
            return True
        if self.out_since_s is None:
            self.out_since_s = self.frame.time_s
        return self.frame.time_s - self.out_since_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.shot_past and not self.shot_counted:
            # Beaten: stand further out (the goal looks smaller from there) and look further ahead.
            self.shot_counted = True
            self.shots_past += 1
            self.depth_m = min(self.current_depth_m() + p.depth_step_m, p.max_depth_m)
        else:
            self.out_since_s = self.frame.time_s
        self.lead_time_s = min(self.current_lead_time_s() + p.lead_time_step_s, p.max_lead_time_s)

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Guarding, on its guard point within out_of_position_m + ``tolerance`` m."""
        return self.state is State.GUARD and self.off_target_m <= self.params.out_of_position_m + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "depth_m": self.current_depth_m(),
            "lead_time_s": self.current_lead_time_s(),
            "shots_past": self.shots_past,
            "off_target_m": self.off_target_m,
            "target_x_m": self.target_x,
            "target_y_m": self.target_y,
        }
