"""Dive: throw the goalie at a fast shot, where the ball will cross its line, at full acceleration.

After the 2002 system's DiveSkill: it intersects the ball's path with a defending line
``x = line_x`` (by default the robot's own x when the dive starts) and drives there with the
robot's full speed and acceleration. When that point cannot be reached before the ball
(``evaluate`` is frustrated: the technique is not working), ``update`` switches technique: from
then on it meets the ball anywhere on its path inside our defense area, at the point with the
most time to spare, which for a shot at an angle is often far from the line point.
Until the shot it stands set on its line, where the line from the ball to the goal's middle
crosses it (``set_on_ball_line``), so that no shot starts from a wrong-footed goalie.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, clamp, distance, goalie_box, line_crossing_y, param, time_to_reach


@dataclass(frozen=True)
class DiveParams:
    min_shot_speed_mps: float = param(
        doc="a ball this fast toward our goal line is a shot to dive at", min=0.1, max=5.0, step=0.05
    )
    post_margin_m: float = param(
        doc="dives at balls crossing the goal line up to this far outside the posts", min=0.0, max=0.5, step=0.01
    )
    lead_time_s: float = param(doc="wants to be in place this long before the ball", min=0.0, max=0.5, step=0.01)
    cover_m: float = param(
        doc="a ball path this close to the robot's centre counts as covered by its body", min=0.0, max=0.11, step=0.005
    )
    set_on_ball_line: bool = param(
        doc="before the shot, stand on its line where the ball-to-goal-middle line crosses it (else stay put)"
    )
    path_samples_count: int = param(
        doc="points tried along the ball's path by the path technique", min=2, max=40, step=1
    )
    wall_margin_m: float = param(
        doc="keeps the robot's centre this far inside the defense area's edges", min=0.0, max=0.3, step=0.01
    )


class State(enum.Enum):
    READY = "ready"  # no shot: hold on the line, face the ball
    DIVE = "dive"  # a shot is on: drive to the block point
    DONE = "done"  # the shot is over (blocked, slowed or going away)


class Technique(enum.Enum):
    LINE = "line"  # the 2002 dive: where the ball crosses the defending line
    PATH = "path"  # anywhere on the ball's path in the defense area, most time to spare


class Dive(Skill):
    """Meet a fast shot on our goal with the robot's body, as fast as the robot can move."""

    Params = DiveParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.line_x_m: float | None = None
        self.technique = Technique.LINE  # adapted; survives re-initialization
        self.technique_switches = 0
        self.state = State.READY
        self.block_x = self.block_y = 0.0
        self.slack_s = math.inf
        self.crossing_y_m = 0.0

    def configure(self, *, line_x_m: float | None = None) -> None:
        """``line_x_m``: the defending line's x (default: the robot's x when the dive starts)."""
        self.line_x_m = None if line_x_m is None else float(line_x_m)

    def initialize(self) -> None:
        self.state = State.READY
        self.line_x: float | None = self.line_x_m
        self.ready_y: float | None = None
        self.slack_s = math.inf
        self.dived = False

    # ----- the shot ----------------------------------------------------------------------

    def shot(self) -> tuple[float, float, float] | None:
        """(crossing y on our goal line, unit velocity x, y) if the ball is a shot on our goal."""
        ball, f, p = self.frame.ball, self.system.field, self.params
        speed = ball.speed
        gx = -f.half_length_m
        if speed < p.min_shot_speed_mps or ball.vx >= 0.0:
            return None
        ux, uy = ball.vx / speed, ball.vy / speed
        y = line_crossing_y(ball.x, ball.y, ux, uy, gx)
        if abs(y) > f.goal_width_m / 2 + p.post_margin_m:
            return None
        # No check that it will still get there: just after a kick the tracked speed is far
        # below the real one, and stepping into a slow roller's path does no harm.
        return y, ux, uy

    def is_valid(self) -> bool:
        """A shot is coming at our goal."""
        return self.shot() is not None

    def ball_time_s(self, s_m: float) -> float:
        """Time for the ball to roll s_m along its path (inf if it stops first)."""
        v, a = self.frame.ball.speed, self.system.ball.rolling_deceleration_mps2
        if a <= 0:
            return s_m / v if v > 0 else math.inf
        disc = v * v - 2 * a * s_m
        return math.inf if disc < 0 else (v - math.sqrt(disc)) / a

    def _area(self) -> tuple[float, float, float]:
        """x range and |y| bound the robot's centre keeps to (our defense area, shrunk)."""
        return goalie_box(
            self.system.field, robot_radius_m=self.system.robot.radius_m, margin_m=self.params.wall_margin_m
        )

    def _slack(self, x: float, y: float, s_m: float) -> float:
        """Time to spare if the robot goes for (x, y): it only needs the point under its body."""
        me = self.me
        d = distance(x, y, me.x, me.y)
        cover = min(self.params.cover_m, d)
        if d > 1e-9:
            x, y = x - (x - me.x) / d * cover, y - (y - me.y) / d * cover
        return self.ball_time_s(s_m) - time_to_reach(me, x, y, self.system.robot) - self.params.lead_time_s

    def _line_point(self, ux: float, uy: float) -> tuple[float, float, float]:
        ball = self.frame.ball
        x_lo, x_hi, y_max = self._area()
        x = clamp(self.line_x if self.line_x is not None else self.me.x, x_lo, x_hi)
        if x >= ball.x:  # the ball is already past the line: meet it at the goal mouth
            x = x_lo
        s = (x - ball.x) / ux
        y = clamp(ball.y + uy * s, -y_max, y_max)
        return x, y, max(s, 0.0)

    def _path_point(self, ux: float, uy: float) -> tuple[float, float, float]:
        """The point of the ball's path inside the defense area with the most time to spare."""
        ball = self.frame.ball
        x_lo, x_hi, y_max = self._area()
        s_end = max((x_lo - ball.x) / ux, 0.0)  # where the path reaches the goal mouth
        s_start = max((x_hi - ball.x) / ux, 0.0)  # where it enters the defense area
        best = None
        n = self.params.path_samples_count
        for i in range(n):
            s = s_start + (s_end - s_start) * i / (n - 1)
            x, y = ball.x + ux * s, ball.y + uy * s
            if abs(y) > y_max:
                continue
            slack = self._slack(x, y, s)
            if best is None or slack > best[3]:
                best = (x, y, s, slack)
        if best is None:
            return self._line_point(ux, uy)
        return best[0], best[1], best[2]

    # ----- hooks -------------------------------------------------------------------------

    def execute(self) -> None:
        me, ball, cmd = self.me, self.frame.ball, self.command
        if self.ready_y is None:
            if not me.seen:  # vision has not found us yet: leave the command as it is
                return
            # Where the robot stands when the dive starts is its line (unless configured).
            self.ready_y = me.y
            if self.line_x is None:
                self.line_x = me.x
        cmd.dribble = False
        cmd.max_speed_mps = 0.0  # the robot's own limit: this is a dive
        face_ball = angle_to(me.x, me.y, ball.x, ball.y)
        shot = self.shot()
        if shot is None:
            if self.dived:
                self.state = State.DONE
            if self.state is State.READY:
                # Set on its line, where the line from the ball to the goal's middle crosses it.
                x_lo, x_hi, _ = self._area()
                x = clamp(self.line_x if self.line_x is not None else me.x, x_lo, x_hi)
                y = self.ready_y
                if self.params.set_on_ball_line and ball.x > x:
                    gx = -self.system.field.half_length_m
                    half = self.system.field.goal_width_m / 2 - self.system.robot.radius_m
                    y = clamp(ball.y * (x - gx) / (ball.x - gx), -half, half)
                cmd.set_pose(x, y, face_ball)
            else:
                cmd.set_pose(me.x, me.y, face_ball)
            self.slack_s = math.inf
            return
        self.state, self.dived = State.DIVE, True
        self.crossing_y_m, ux, uy = shot
        if self.technique is Technique.LINE:
            x, y, s = self._line_point(ux, uy)
        else:
            x, y, s = self._path_point(ux, uy)
        self.block_x, self.block_y = x, y
        self.slack_s = self._slack(x, y, s)
        cmd.set_pose(x, y, math.atan2(-uy, -ux))
        self.debug.line(ball.x, ball.y, x, y, "red")
        self.debug.circle(x, y, self.system.robot.radius_m, "red")

    def evaluate(self) -> bool:
        """Frustrated while diving at a point the robot cannot reach before the ball."""
        return not (self.state is State.DIVE and self.slack_s < 0.0)

    def update(self) -> None:
        if self.last_evaluation is False and self.technique is Technique.LINE:
            # The line point is out of reach: cut the ball's path where there is time to spare.
            self.technique = Technique.PATH
            self.technique_switches += 1

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The shot it dived at is over: the ball is no longer a shot on our goal."""
        return self.state is State.DONE

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "technique": self.technique.value,
            "slack_s": self.slack_s if math.isfinite(self.slack_s) else 9.99,
            "block_x_m": self.block_x,
            "block_y_m": self.block_y,
            "crossing_y_m": self.crossing_y_m,
        }
