"""Cut goal: a defender between the ball and our goal, out in front of the defense area.

After the 2002 system's CutGoalSkill: it takes the bisector of the angle our posts make, seen
from the ball, and stands on it at the distance from the ball where its body covers that whole
angle (robot radius over the sine of the half angle), scaled by ``coverage_frac`` for margin;
the point slides along the bisector to stay outside our defense area and clear of the ball,
and navigation keeps its path out of the area. When a shot comes it steps onto the ball's
path. A ball inside our defense area is the goalie's: ``is_valid`` is false and the robot stops
where it is, outside the area, facing the ball.

``evaluate`` is frustrated when a shot got past it, or when it stays out of position too long;
``update`` then covers more tightly (stands closer to the ball, so its body hides more of the
goal) and looks further ahead at a moving ball.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, distance, goal_bisector, line_crossing_y, param


@dataclass(frozen=True)
class CutGoalParams:
    coverage_frac: float = param(
        doc="stands at this fraction of the distance where its body just covers the goal", min=0.3, max=1.5, step=0.01
    )
    coverage_step_frac: float = param(
        doc="coverage fraction taken off after a shot got past", min=0.0, max=0.3, step=0.01
    )
    min_coverage_frac: float = param(
        doc="the adapted coverage fraction never drops below this", min=0.2, max=1.5, step=0.01
    )
    min_ball_distance_m: float = param(doc="never stands closer to the ball than this", min=0.15, max=2.0, step=0.01)
    area_margin_m: float = param(
        doc="keeps the robot's centre this far outside our defense area", min=0.0, max=0.5, step=0.01
    )
    post_margin_m: float = param(
        doc="covers the goal as if it were this much wider on each side", min=-0.2, max=0.5, step=0.01
    )
    lead_time_s: float = param(
        doc="covers from where a moving ball will be this much later", min=0.0, max=1.0, step=0.02
    )
    lead_time_step_s: float = param(
        doc="lead time added after being out of position too long", min=0.0, max=0.5, step=0.01
    )
    max_lead_time_s: float = param(doc="the adapted lead time never grows past this", min=0.0, max=1.5, step=0.05)
    approach_decel_mps2: float = param(
        doc="brakes for the cover point as if it could only decelerate this hard (absorbs vision delay)",
        min=0.5,
        max=6.0,
        step=0.1,
    )
    shot_speed_mps: float = param(
        doc="a ball this fast toward our goal is a shot to step into", min=0.2, max=5.0, step=0.05
    )
    out_of_position_m: float = param(
        doc="this far from the cover point is out of position", min=0.02, max=1.0, step=0.01
    )
    patience_s: float = param(doc="frustrated after being out of position this long", min=0.1, max=5.0, step=0.1)


class State(enum.Enum):
    COVER = "cover"  # on the bisector, covering the goal from the ball
    BLOCK = "block"  # a shot: on its path
    BEATEN = "beaten"  # the shot is past: nothing more to do until the ball is back in front
    WAIT = "wait"  # the ball is in our defense area: the goalie's; wait outside it


class CutGoal(Skill):
    """Stand where the robot's body hides our goal from the ball, outside the defense area."""

    Params = CutGoalParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = State.COVER
        self.coverage_frac: float | None = None  # adapted; None = the param's
        self.lead_time_s: float | None = None
        self.shots_past = 0
        self.target_x = self.target_y = 0.0
        self.off_target_m = 0.0
        self.cover_distance_m = 0.0

    def current_coverage_frac(self) -> float:
        return self.params.coverage_frac if self.coverage_frac is None else self.coverage_frac

    def current_lead_time_s(self) -> float:
        return self.params.lead_time_s if self.lead_time_s is None else self.lead_time_s

    def is_valid(self) -> bool:
        """The ball is in front of our defense area (there is something to cut off)."""
        ball, f = self.frame.ball, self.system.field
        return not f.in_defense_area(ball.x, ball.y, ours=True)

    def initialize(self) -> None:
        self.state = State.COVER
        self.out_since_s: float | None = None
        self.shot_past = False

    # ----- geometry ----------------------------------------------------------------------

    def _outside_area(self, x: float, y: float) -> bool:
        f, m = self.system.field, self.system.robot.radius_m + self.params.area_margin_m
        return not f.in_defense_area(x, y, ours=True, margin_m=m)

    def cover_point(self, bx: float, by: float) -> tuple[float, float]:
        """On the bisector from (bx, by), where the body covers coverage_frac of the goal."""
        p, f = self.params, self.system.field
        bisector, half_angle = goal_bisector(bx, by, -f.half_length_m, f.goal_width_m / 2 + p.post_margin_m)
        ux, uy = math.cos(bisector), math.sin(bisector)
        block_r = self.system.robot.radius_m + self.system.ball.radius_m
        d = self.current_coverage_frac() * block_r / max(math.sin(half_angle), 1e-3)
        d = max(d, p.min_ball_distance_m)
        # Slide toward the ball along the bisector until outside the defense area.
        x, y = bx + ux * d, by + uy * d
        if not self._outside_area(x, y):
            lo, hi = 0.0, d  # bisect: 0 (the ball, outside) .. d (inside)
            for _ in range(20):
                mid = (lo + hi) / 2
                if self._outside_area(bx + ux * mid, by + uy * mid):
                    lo = mid
                else:
                    hi = mid
            d = lo
            x, y = bx + ux * d, by + uy * d
        self.cover_distance_m = d
        if not self._outside_area(x, y):  # the ball itself is in (or beside) the area
            x, y = self._push_out(x, y)
        return x, y

    def _push_out(self, x: float, y: float) -> tuple[float, float]:
        """The nearest point to (x, y) just outside our defense area, grown by the margin."""
        f, m = self.system.field, self.system.robot.radius_m + self.params.area_margin_m + 0.01
        front_x = -f.half_length_m + f.defense_area_depth_m + m
        side_y = f.defense_area_width_m / 2 + m
        if front_x - x <= side_y - abs(y):
            return front_x, y
        return x, math.copysign(side_y, y if y != 0 else 1.0)

    def _route(self, tx: float, ty: float) -> tuple[float, float]:
        """(tx, ty), or the area's corner first if the straight way there crosses the area."""
        me = self.me
        for i in range(1, 11):
            k = i / 10
            if not self._outside_area(me.x + (tx - me.x) * k, me.y + (ty - me.y) * k):
                f, m = self.system.field, self.system.robot.radius_m + self.params.area_margin_m + 0.03
                return -f.half_length_m + f.defense_area_depth_m + m, math.copysign(f.defense_area_width_m / 2 + m, ty)
        return tx, ty

    def _shot(self) -> tuple[float, float] | None:
        """Unit velocity of the ball if it is a shot at our goal (and still in front of us)."""
        ball, f, p = self.frame.ball, self.system.field, self.params
        if ball.speed < p.shot_speed_mps or ball.vx >= 0:
            return None
        ux, uy = ball.vx / ball.speed, ball.vy / ball.speed
        y = line_crossing_y(ball.x, ball.y, ux, uy, -f.half_length_m)
        if abs(y) > f.goal_width_m / 2 + p.post_margin_m + 0.1:
            return None
        return ux, uy

    # ----- hooks -------------------------------------------------------------------------

    def execute(self) -> None:
        p, me, ball, cmd = self.params, self.me, self.frame.ball, self.command
        cmd.dribble, cmd.max_speed_mps = False, 0.0
        cmd.avoid_defense_areas = True  # never through our defense area, whatever the target
        face_ball = angle_to(me.x, me.y, ball.x, ball.y)
        if not self.is_valid():
            # Not this skill's ball: stop where we are (just outside the area if we are in it).
            self.state, self.off_target_m = State.WAIT, 0.0
            x, y = (me.x, me.y) if self._outside_area(me.x, me.y) else self._push_out(me.x, me.y)
            cmd.set_pose(x, y, face_ball)
            return
        shot = self._shot()
        r = self.system.robot.radius_m
        if shot is not None:
            ux, uy = shot
            rx, ry = me.x - ball.x, me.y - ball.y
            along = rx * ux + ry * uy
            if along < -r:  # the ball is past us
                if self.state is not State.BEATEN:
                    self.shot_past = True
                self.state = State.BEATEN
                cmd.set_pose(me.x, me.y, face_ball)
                self.off_target_m = 0.0
                return
            # Onto the ball's path, straight across (the shortest way), outside the area.
            self.state = State.BLOCK
            tx, ty = ball.x + ux * along, ball.y + uy * along
            if not self._outside_area(tx, ty):
                tx, ty = self._push_out(tx, ty)
            self.target_x, self.target_y, self.off_target_m = tx, ty, 0.0
            cmd.set_pose(*self._route(tx, ty), math.atan2(-uy, -ux))
            self.debug.line(ball.x, ball.y, tx, ty, "red")
            return
        if self.state is not State.COVER:
            self.state, self.shot_past = State.COVER, False
        lead = self.current_lead_time_s()
        tx, ty = self.cover_point(ball.x + ball.vx * lead, ball.y + ball.vy * lead)
        self.target_x, self.target_y = tx, ty
        self.off_target_m = distance(tx, ty, me.x, me.y)
        cmd.set_pose(*self._route(tx, ty), face_ball)
        cmd.max_speed_mps = max(math.sqrt(2 * p.approach_decel_mps2 * self.off_target_m), 0.1)
        self.debug.line(ball.x, ball.y, tx, ty, "yellow")

    def evaluate(self) -> bool:
        """Frustrated when a shot got past, or out of position for too long."""
        if self.shot_past:
            return False
        if self.state is not State.COVER or self.off_target_m <= self.params.out_of_position_m:
            self.out_since_s = None
            return True
        if self.out_since_s is None:
            self.out_since_s = self.frame.time_s
        return self.frame.time_s - self.out_since_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        p = self.params
        if self.shot_past:
            # Beaten: stand closer to the ball, where the body hides more of the goal.
            self.shot_past = False
            self.shots_past += 1
            self.coverage_frac = max(self.current_coverage_frac() - p.coverage_step_frac, p.min_coverage_frac)
        else:
            # Cannot keep up with the ball: aim further ahead of it.
            self.out_since_s = self.frame.time_s
            self.lead_time_s = min(self.current_lead_time_s() + p.lead_time_step_s, p.max_lead_time_s)

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Covering, on its cover point within out_of_position_m + ``tolerance`` m."""
        return self.state is State.COVER and self.off_target_m <= self.params.out_of_position_m + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "coverage_frac": self.current_coverage_frac(),
            "lead_time_s": self.current_lead_time_s(),
            "cover_distance_m": self.cover_distance_m,
            "shots_past": self.shots_past,
            "off_target_m": self.off_target_m,
        }
