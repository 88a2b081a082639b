"""Simple screen: stand between an opponent and the ball, hugging the opponent.

After the 2002 system's SimpleScreenSkill: on the line from the opponent (point A) to the ball
(point B), a grace distance from the opponent (both radii plus a clearance), facing the ball
(point C), and never inside our defense area. ``mark`` runs it with its own distance.

``evaluate`` is frustrated when the robot has not been between the opponent and the ball for
too long (the opponent is getting round it); ``update`` then predicts the opponent further
ahead, so the screen moves where the opponent is going rather than where it was.

Hugging the opponent is the point, so it opts out of navigation's robot avoidance (it goes
round the opponent its own way, ``detour_m``), and in contact it leans in (``brace_m``).
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, clamp_point, distance, param, point_at, time_to_reach


@dataclass(frozen=True)
class SimpleScreenParams:
    clearance_m: float = param(
        doc="gap kept between the robot and the opponent (beyond both radii)", min=0.0, max=1.0, step=0.01
    )
    ball_gap_m: float = param(
        doc="never closer to the ball than this (surface to surface): holds its ground there",
        min=0.0,
        max=1.0,
        step=0.01,
    )
    race_margin_s: float = param(
        doc="against an opponent coming on, takes the point it reaches this long before it", min=0.0, max=1.0, step=0.02
    )
    min_opponent_speed_mps: float = param(
        doc="assumes the opponent comes on at least this fast when racing it", min=0.05, max=3.0, step=0.05
    )
    lead_time_s: float = param(doc="screens where the opponent will be this much later", min=0.0, max=1.0, step=0.02)
    lead_time_step_s: float = param(doc="lead time added after each frustration", min=0.0, max=0.5, step=0.01)
    max_lead_time_s: float = param(doc="the adapted lead time never grows past this", min=0.0, max=1.5, step=0.05)
    detour_m: float = param(
        doc="goes round the opponent this far from it when it stands in the way", min=0.0, max=0.5, step=0.01
    )
    ball_clearance_m: float = param(
        doc="passes the ball this far from it (surface to surface) on the way", min=0.0, max=0.5, step=0.01
    )
    ball_lookahead_s: float = param(
        doc="avoids where a rolling ball will be this much later", min=0.0, max=1.0, step=0.05
    )
    approach_decel_mps2: float = param(
        doc="brakes for the screen point as if it could only decelerate this hard (absorbs vision delay)",
        min=0.5,
        max=6.0,
        step=0.1,
    )
    brace_m: float = param(
        doc="leans this far into an opponent that pushes against the screen", min=0.0, max=0.3, step=0.01
    )
    off_line_m: float = param(
        doc="farther than this off the opponent-ball line is not screening", min=0.02, max=0.5, step=0.01
    )
    arrive_m: float = param(
        doc="within this of the opponent-ball line is in position (is_finished)", min=0.01, max=0.5, step=0.01
    )
    patience_s: float = param(doc="frustrated after not screening for this long", min=0.1, max=5.0, step=0.1)


class State(enum.Enum):
    GET_BETWEEN = "get between"  # on its way to the screen point
    DETOUR = "detour"  # the opponent stands in the way: going round it
    SCREEN = "screen"  # between the opponent and the ball


class SimpleScreen(Skill):
    """Keep an opponent from the ball by standing in its way."""

    Params = SimpleScreenParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.opponent_id = 0
        self.distance_m: float | None = None  # centre to centre; None = both radii + clearance
        self.lead_time_s: float | None = None  # adapted; None = the param's
        self.state = State.GET_BETWEEN
        self.frustrations = 0
        self.off_line = 0.0
        self.target_x = self.target_y = 0.0

    def configure(self, *, opponent_id: int = 0, distance_m: float | None = None) -> None:
        """``opponent_id``: their robot to screen; ``distance_m``: centre-to-centre distance
        to keep from it (default: both radii plus the clearance)."""
        self.opponent_id = int(opponent_id)
        self.distance_m = None if distance_m is None else float(distance_m)

    def current_lead_time_s(self) -> float:
        return self.params.lead_time_s if self.lead_time_s is None else self.lead_time_s

    def screen_distance_m(self) -> float:
        if self.distance_m is not None:
            return self.distance_m
        return 2 * self.system.robot.radius_m + self.params.clearance_m

    def is_valid(self) -> bool:
        """The opponent is on the field (vision sees it)."""
        return self.opponent_id in self.frame.theirs

    def initialize(self) -> None:
        self.state = State.GET_BETWEEN
        self.unscreened_since_s: float | None = None
        self.best_m = math.inf

    def between(self) -> tuple[bool, float]:
        """(is the robot between the opponent and the ball, its distance off their line)."""
        me, ball = self.me, self.frame.ball
        opp = self.frame.theirs[self.opponent_id]
        dx, dy = ball.x - opp.x, ball.y - opp.y
        n = math.hypot(dx, dy)
        if n < 1e-6:
            return False, distance(me.x, me.y, opp.x, opp.y)
        rx, ry = me.x - opp.x, me.y - opp.y
        along, off = (rx * dx + ry * dy) / n, abs(-rx * dy + ry * dx) / n
        return 0.0 < along < n and off <= self.params.off_line_m, off

    def screen_point(self) -> tuple[float, float]:
        p, ball, rob, f = self.params, self.frame.ball, self.system.robot, self.system.field
        opp = self.frame.theirs[self.opponent_id]
        lead = self.current_lead_time_s()
        ax, ay = opp.x + opp.vx * lead, opp.y + opp.vy * lead
        dx, dy = ball.x - ax, ball.y - ay
        n = math.hypot(dx, dy)
        if n < 1e-6:
            return ax, ay
        # Never closer to the ball than ball_gap_m: when the opponent comes on, hold the
        # ground in front of the ball instead of backing into it.
        keep_off_ball = rob.radius_m + self.system.ball.radius_m + p.ball_gap_m
        d_max = max(n - keep_off_ball, 0.0)
        d_hug = min(self.screen_distance_m(), d_max)
        # Racing an opponent that comes on: the point nearest to it that we reach first, braked
        # to 1 m/s there (flying past the line at full speed, it would have to come back).
        ux, uy = dx / n, dy / n
        closing = max(opp.vx * ux + opp.vy * uy, p.min_opponent_speed_mps)
        d = d_max
        steps = 8
        for i in range(steps + 1):
            di = d_hug + (d_max - d_hug) * i / steps
            t_opp = max(di - 2 * rob.radius_m, 0.0) / closing
            t_me = time_to_reach(self.me, ax + ux * di, ay + uy * di, rob, final_speed_mps=1.0)
            if t_me + p.race_margin_s <= t_opp:
                d = di
                break
        x, y = ax + ux * d, ay + uy * d
        # Keep out of our defense area (the goalie's) and inside the field.
        front = -f.half_length_m + f.defense_area_depth_m + rob.radius_m + self.system.ball.radius_m
        if x < front and abs(y) < f.defense_area_width_m / 2 + rob.radius_m:
            x = front
        return clamp_point(x, y, f.half_length_m, f.half_width_m)

    def execute(self) -> None:
        p, me, ball, cmd = self.params, self.me, self.frame.ball, self.command
        cmd.dribble = False
        face_ball = angle_to(me.x, me.y, ball.x, ball.y)
        if self.opponent_id not in self.frame.theirs:
            cmd.set_pose(me.x, me.y, face_ball)
            return
        opp = self.frame.theirs[self.opponent_id]
        tx, ty = self.screen_point()
        self.target_x, self.target_y = tx, ty
        screening, self.off_line = self.between()
        rob, rb = self.system.robot.radius_m, self.system.ball.radius_m
        # Round the opponent, and round where a rolling ball is about to be.
        look = p.ball_lookahead_s
        obstacles = [
            (opp.x, opp.y, 2 * rob + p.detour_m),
            (ball.x, ball.y, rob + rb + p.ball_clearance_m),
            (ball.x + ball.vx * look, ball.y + ball.vy * look, rob + rb + p.ball_clearance_m),
        ]
        way = _detour(me.x, me.y, tx, ty, obstacles)
        if way is not None:
            gx, gy = way
            self.state = State.DETOUR
        else:
            gx, gy = tx, ty
            self.state = State.SCREEN if screening else State.GET_BETWEEN
        # Brake early for the screen point (vision lags); no need to for a detour's waypoint.
        dist = distance(tx, ty, me.x, me.y)
        cmd.max_speed_mps = 0.0 if way is not None else max(math.sqrt(2 * p.approach_decel_mps2 * dist), 0.3)
        gap = distance(me.x, me.y, opp.x, opp.y)
        if self.state is State.SCREEN and gap < self.screen_distance_m() + 0.03:
            # In contact with it: lean in, or motion control (easing off near the target) lets it shove us back.
            gx, gy = point_at(tx, ty, angle_to(tx, ty, opp.x, opp.y), p.brace_m)
            cmd.max_speed_mps = 0.0
        cmd.set_pose(gx, gy, face_ball)
        # Hugging the opponent is the point (navigation would keep us off it); the way round it is our own detour.
        cmd.avoid_robots = False
        self.debug.line(opp.x, opp.y, ball.x, ball.y, "orange")
        self.debug.circle(tx, ty, 0.05, "orange")

    def evaluate(self) -> bool:
        """Frustrated when it has not been screening, nor getting 5 cm closer to the screen
        point, for longer than patience_s (on its way there it is not frustrated)."""
        if self.state is State.SCREEN:
            self.unscreened_since_s, self.best_m = None, math.inf
            return True
        to_go = distance(self.target_x, self.target_y, self.me.x, self.me.y)
        if self.unscreened_since_s is None or to_go < self.best_m - 0.05:
            self.unscreened_since_s, self.best_m = self.frame.time_s, to_go
        return self.frame.time_s - self.unscreened_since_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is False:
            # The opponent keeps getting round: screen where it is going, not where it is.
            p = self.params
            self.frustrations += 1
            self.lead_time_s = min(self.current_lead_time_s() + p.lead_time_step_s, p.max_lead_time_s)
            self.unscreened_since_s, self.best_m = self.frame.time_s, math.inf

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Screening: between the opponent and the ball, within arrive_m + ``tolerance`` m of
        their line (pushed back along it by the opponent still counts)."""
        return self.state is State.SCREEN and self.off_line <= self.params.arrive_m + tolerance

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "lead_time_s": self.current_lead_time_s(),
            "screen_distance_m": self.screen_distance_m(),
            "off_line_m": self.off_line,
            "frustrations": self.frustrations,
        }


def _detour(
    x: float, y: float, tx: float, ty: float, obstacles: list[tuple[float, float, float]]
) -> tuple[float, float] | None:
    """A waypoint round the first obstacle (x, y, keep-off radius) on the way from (x, y) to
    (tx, ty), on the side the path already passes it; None if the way is clear."""
    sx, sy = tx - x, ty - y
    sn = math.hypot(sx, sy)
    if sn < 1e-6:
        return None
    first: tuple[float, float, float, float] | None = None
    for ox, oy, keep in obstacles:
        if distance(ox, oy, x, y) < keep * 0.9:
            continue  # already next to it: go straight
        t = ((ox - x) * sx + (oy - y) * sy) / (sn * sn)
        if not 0.0 < t < 1.0:
            continue
        if math.hypot(ox - (x + sx * t), oy - (y + sy * t)) < keep and (first is None or t < first[3]):
            first = (ox, oy, keep, t)
    if first is None:
        return None
    ox, oy, keep, _ = first
    side = math.copysign(1.0, -sy * (ox - x) + sx * (oy - y))  # + : obstacle on the path's left
    nx, ny = sy / sn * side, -sx / sn * side  # unit normal pointing away from it
    # Beside it and a little past it, so the robot does not brake at the waypoint.
    past = min(keep, max(distance(tx, ty, ox, oy) - keep, 0.0))
    return ox + nx * (keep + 0.05) + sx / sn * past, oy + ny * (keep + 0.05) + sy / sn * past
