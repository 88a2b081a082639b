"""Rotate around ball: orbit the ball at a radius until facing a target through it, never touching it.

After the 2002 system's RotateAroundBall: each frame the robot aims a rotation step further
round the ball (its "next angle", at most ``orbit_step_deg`` ahead of where it is now) and faces
the pivot. Unlike the 2002 skill, which pivoted with the dribbler on the ball, this one keeps an
orbit radius, so it can line up a kick or a pass without disturbing a ball it does not own yet.
The orbit goes the short way round; when that way is blocked (no progress for ``patience_s``),
``update`` turns it round. When the spot behind the ball lies beyond a wall (a ball against the
touch line, the target across the field) there is no orbit to do: ``is_valid`` says so and the
robot holds still, clear of the ball.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_diff, angle_to, clamp, distance, param, point_at


@dataclass(frozen=True)
class RotateAroundBallParams:
    orbit_radius_m: float = param(doc="robot centre to ball centre while orbiting", min=0.14, max=1.0, step=0.01)
    orbit_step_deg: float = param(doc="aims this far ahead round the circle each frame", min=5.0, max=60.0, step=1.0)
    orbit_speed_mps: float = param(doc="top speed while orbiting", min=0.2, max=3.0, step=0.05)
    radius_tolerance_m: float = param(doc="finished within this of the orbit radius", min=0.005, max=0.2, step=0.005)
    facing_tolerance_deg: float = param(doc="finished facing the target within this", min=0.5, max=30.0, step=0.5)
    touch_clearance_m: float = param(
        doc="robot body this close to the ball counts as touching it", min=0.0, max=0.1, step=0.005
    )
    ball_lookahead_s: float = param(
        doc="orbits where a rolling ball will be this much later", min=0.0, max=1.0, step=0.05
    )
    patience_s: float = param(
        doc="frustrated after this long without getting progress_deg closer", min=0.2, max=10.0, step=0.1
    )
    progress_deg: float = param(
        doc="angle the orbit must gain within patience_s to count as progress", min=1.0, max=45.0, step=1.0
    )
    radius_step_m: float = param(doc="orbit radius added after touching the ball", min=0.0, max=0.2, step=0.01)


class State(enum.Enum):
    APPROACH = "approach"  # getting onto the circle
    ORBIT = "orbit"  # going round it
    SETTLE = "settle"  # at the spot behind the ball, turning to face the target
    DONE = "done"


class RotateAroundBall(Skill):
    """Orbit the ball at ``orbit_radius_m`` to the spot behind it on the line to the target."""

    Params = RotateAroundBallParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target: tuple[float, float] | None = None
        self.state = State.APPROACH
        self.direction = 0  # +1 counter-clockwise, -1 clockwise, 0 not chosen yet (the short way)
        self.switches = 0
        self.extra_radius_m = 0.0
        self.angle_error_deg = 180.0
        self.radius_error_m = math.inf
        self.touched = False

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: the point to face through the ball (default: the centre of their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def aim(self) -> tuple[float, float]:
        return self.target if self.target is not None else self.system.field.their_goal

    def radius_m(self) -> float:
        return self.params.orbit_radius_m + self.extra_radius_m

    def behind_spot(self) -> tuple[float, float]:
        """Where the orbit ends: on the circle round the pivot, on the far side from the target."""
        bx, by = self._pivot()
        tx, ty = self.aim()
        return point_at(bx, by, angle_to(tx, ty, bx, by), self.radius_m())

    def is_valid(self) -> bool:
        """A ball to orbit: seen, slow enough to follow round, and the spot behind it inside the walls."""
        ball, f, rob = self.frame.ball, self.system.field, self.system.robot
        if not ball.seen or ball.speed >= 1.0:
            return False
        sx, sy = self.behind_spot()
        return abs(sx) <= f.wall_x_m - rob.radius_m and abs(sy) <= f.wall_y_m - rob.radius_m

    def initialize(self) -> None:
        self.state = State.APPROACH
        self.direction = 0
        self.best_deg = math.inf
        self.best_at_s = 0.0
        self.touched = False

    def _pivot(self) -> tuple[float, float]:
        ball, la = self.frame.ball, self.params.ball_lookahead_s
        return ball.x + ball.vx * la, ball.y + ball.vy * la

    def execute(self) -> None:
        p, me = self.params, self.me
        if not self.is_valid():
            # No orbit to the spot behind the ball (it is beyond a wall) or no ball to follow: hold still.
            self.command.hold(me.x, me.y, me.heading)
            return
        bx, by = self._pivot()
        tx, ty = self.aim()
        radius = self.radius_m()
        # The spot behind the ball: polar angle (seen from the ball) pointing away from the target.
        goal_phi = angle_to(tx, ty, bx, by)
        phi = angle_to(bx, by, me.x, me.y)
        dist = distance(me.x, me.y, bx, by)
        delta = angle_diff(goal_phi, phi)
        if abs(delta) > math.radians(p.orbit_step_deg):
            short = 1 if delta > 0 else -1
            if self.direction == 0:
                # Pick a way once (the short one unless it is blocked), so that noise near
                # 180 degrees cannot flip it every frame.
                self.direction = short
                if self._blocked(bx, by, phi, delta, radius) and not self._blocked(
                    bx, by, phi, delta - short * math.tau, radius
                ):
                    self.direction = -short
            elif abs(delta) > math.radians(60):
                # Something moved onto our way while the other way is clear: turn round.
                ahead = delta if (delta > 0) == (self.direction > 0) else delta + self.direction * math.tau
                other = ahead - self.direction * math.tau
                if self._blocked(bx, by, phi, ahead, radius, limit=math.radians(90)) and not self._blocked(
                    bx, by, phi, other, radius
                ):
                    self.direction = -self.direction
                    self.switches += 1
        wrong_way = (delta > 0) != (self.direction > 0)
        if self.direction != 0 and abs(delta) > math.radians(p.orbit_step_deg) and wrong_way:
            delta += self.direction * math.tau  # keep going the chosen way, even the long way round
        self.angle_error_deg = math.degrees(abs(angle_diff(goal_phi, phi)))
        self.radius_error_m = dist - radius
        rob = self.system.robot
        self.touched = self.touched or dist < rob.radius_m + self.system.ball.radius_m + p.touch_clearance_m

        step = math.radians(p.orbit_step_deg)
        # From outside the circle, head for the tangent point: the straight way that stays off it.
        reach = max(step, math.acos(radius / dist)) if dist > radius else step
        d = clamp(delta, -reach, reach)
        # Within a step, the carrot lies on a circle grown so that the chord never cuts inside the orbit.
        carrot_r = radius / math.cos(d / 2) if abs(d) <= step else radius
        nxt = phi + d
        cx, cy = point_at(bx, by, nxt, carrot_r)
        cmd = self.command
        cmd.dribble = False
        if self.is_finished():
            self.state = State.DONE
        elif abs(self.radius_error_m) > 3 * p.radius_tolerance_m + 0.05 and self.angle_error_deg > p.orbit_step_deg:
            self.state = State.APPROACH
        elif self.angle_error_deg > p.facing_tolerance_deg:
            self.state = State.ORBIT
        else:
            self.state = State.SETTLE
        if self.state in (State.SETTLE, State.DONE):
            gx, gy = point_at(bx, by, goal_phi, radius)
            cmd.set_pose(gx, gy, angle_to(gx, gy, tx, ty))
            cmd.max_speed_mps = min(p.orbit_speed_mps, 1.0)
        else:
            cmd.set_pose(cx, cy, angle_to(cx, cy, bx, by))
            cmd.max_speed_mps = 0.0 if self.state is State.APPROACH else p.orbit_speed_mps
        self.debug.circle(bx, by, radius, "cyan")
        self.debug.point(cx, cy, "orange")
        self.debug.line(bx, by, tx, ty, "yellow")

    def _blocked(
        self, bx: float, by: float, phi: float, sweep: float, radius: float, *, limit: float = math.tau
    ) -> bool:
        """Is the arc from polar angle ``phi`` through ``sweep`` (signed) blocked by a robot or a wall?"""
        rob, f = self.system.robot, self.system.field
        keep_m = 2 * rob.radius_m + 0.03
        wall_x, wall_y = f.wall_x_m - rob.radius_m, f.wall_y_m - rob.radius_m
        others = [r for r in self.frame.theirs.values()]
        others += [r for r in self.frame.ours.values() if r.robot_id != self.robot_id]
        sweep = math.copysign(min(abs(sweep), limit), sweep)
        steps = max(1, int(abs(sweep) / math.radians(10)))
        for i in range(1, steps + 1):
            a = phi + sweep * i / steps
            px, py = point_at(bx, by, a, radius)
            if abs(px) > wall_x or abs(py) > wall_y:
                return True
            if any(distance(r.x, r.y, px, py) < keep_m for r in others):
                return True
        return False

    def evaluate(self) -> bool:
        """Frustrated when the orbit stops closing in (blocked), or the robot touched the ball."""
        if self.touched:
            return False
        if self.state in (State.SETTLE, State.DONE):
            return True
        t = self.timer.elapsed_s()
        progress = self.angle_error_deg + math.degrees(abs(self.radius_error_m) / self.radius_m())
        if progress < self.best_deg - self.params.progress_deg:
            self.best_deg, self.best_at_s = progress, t
        return t - self.best_at_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is not False:
            return
        if self.touched:
            # Came too close: orbit wider from now on.
            self.extra_radius_m = min(self.extra_radius_m + self.params.radius_step_m, 0.5)
            self.touched = False
            return
        if self.frustrated_for_s == 0.0:
            # Blocked this way round: go the other way, and measure progress from here.
            self.direction = -self.direction if self.direction != 0 else 1
            self.switches += 1
            self.best_deg, self.best_at_s = math.inf, self.timer.elapsed_s()

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """On the orbit (within radius tolerance) behind the ball, facing the target.

        ``tolerance`` widens both: metres on the radius, degrees on the facing.
        """
        p, me = self.params, self.me
        bx, by = self._pivot()
        tx, ty = self.aim()
        dist = distance(me.x, me.y, bx, by)
        if abs(dist - self.radius_m()) > p.radius_tolerance_m + tolerance:
            return False
        tol = math.radians(p.facing_tolerance_deg + tolerance)
        facing_target = abs(angle_diff(angle_to(me.x, me.y, tx, ty), me.heading)) <= tol
        behind_ball = abs(angle_diff(angle_to(me.x, me.y, bx, by), me.heading)) <= tol
        return facing_target and behind_ball

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "angle_error_deg": self.angle_error_deg,
            "radius_error_m": self.radius_error_m,
            "radius_m": self.radius_m(),
            "direction": self.direction,
            "switches": self.switches,
        }
