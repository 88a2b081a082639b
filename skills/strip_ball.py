"""Strip ball: take the ball off an opponent that holds it on its dribbler.

After the 2002 system's StripBall: approach a point beside the holder's mouth (a standoff,
off head-on by an approach angle, on the left or right), attack through the ball with the
dribbler on so that the ball is pushed out along the holder's flat front and into our mouth,
then scoop it away: back off holding it, and turn for home once clear. If the ball comes
loose it is collected with intercept_ball. Frustrated when the holder keeps the ball through
an attack, the approach makes no progress or the ball is lost again; ``update`` then attacks
from the other side at a wider angle. A ball nobody has held since the strip began is not its
job (``is_valid``): it holds still. Its approach goes round the holder on its own and its attack
is contact, so those opt out of navigation's robot avoidance.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import (
    RobotObservation,
    Skill,
    angle_diff,
    angle_to,
    clamp,
    clamp_point,
    distance,
    param,
    point_at,
    point_segment_distance,
)


@dataclass(frozen=True)
class StripBallParams:
    approach_angle_deg: float = param(
        doc="attack this far off head-on into the holder's mouth", min=10.0, max=80.0, step=1.0
    )
    approach_angle_step_deg: float = param(
        doc="added to the angle after a frustrated attack", min=0.0, max=30.0, step=1.0
    )
    max_approach_angle_deg: float = param(doc="the adapted angle never grows past this", min=10.0, max=80.0, step=1.0)
    standoff_m: float = param(
        doc="distance from the ball of the point the attack starts from", min=0.15, max=0.8, step=0.01
    )
    approach_tolerance_m: float = param(doc="this close to the standoff point, attack", min=0.01, max=0.3, step=0.01)
    settle_speed_mps: float = param(
        doc="attacks only once moving this slowly relative to the holder", min=0.05, max=2.0, step=0.05
    )
    keep_off_m: float = param(doc="goes round the holder this far from its centre", min=0.18, max=0.6, step=0.01)
    approach_speed_mps: float = param(doc="top approach speed relative to the holder", min=0.2, max=3.0, step=0.05)
    brake_frac: float = param(
        doc="fraction of the rated deceleration the approach plans to brake with", min=0.1, max=1.0, step=0.05
    )
    attack_speed_mps: float = param(doc="speed of the attack through the ball", min=0.2, max=3.0, step=0.05)
    mouth_offset_m: float = param(
        doc="shifts the mouth toward the side the ball squeezes out to", min=-0.05, max=0.08, step=0.005
    )
    push_through_m: float = param(doc="drives the mouth this far past the ball", min=0.0, max=0.3, step=0.01)
    grab_distance_m: float = param(
        doc="a loose ball this close is grabbed directly, farther ones intercepted", min=0.1, max=1.5, step=0.05
    )
    grab_lookahead_s: float = param(doc="grabs where a loose ball will be this much later", min=0.0, max=1.0, step=0.05)
    escape_speed_mps: float = param(doc="carries the ball away at this speed", min=0.2, max=3.0, step=0.05)
    escape_distance_m: float = param(doc="carries the ball this far from the holder", min=0.1, max=2.0, step=0.05)
    turn_distance_m: float = param(
        doc="turns its back on the opponent once this far from it", min=0.1, max=1.5, step=0.05
    )
    secure_distance_m: float = param(
        doc="ball this far from every opponent mouth is secured", min=0.1, max=1.0, step=0.01
    )
    attack_timeout_s: float = param(
        doc="frustrated when the holder still has the ball this long into an attack", min=0.1, max=5.0, step=0.05
    )
    approach_patience_s: float = param(
        doc="frustrated after approaching this long without getting 5 cm closer", min=0.2, max=10.0, step=0.1
    )


class State(enum.Enum):
    APPROACH = "approach"
    ATTACK = "attack"
    GRAB = "grab"
    SCOOP = "scoop"
    COLLECT = "collect"


class Side(enum.Enum):
    """Which side of the holder's mouth the attack comes from (seen from the holder)."""

    LEFT = 1
    RIGHT = -1


def holder_of_ball(skill: Skill, reach_m: float = 0.025) -> RobotObservation | None:
    """The opponent holding the ball (vision's view): the ball within ``reach_m`` of its mouth
    point, where a dribbler keeps it; a ball pushed farther off has slipped the dribbler."""
    ball = skill.frame.ball
    mouth = skill.system.robot.front_distance_m + skill.system.ball.radius_m
    best, best_d = None, reach_m
    for r in skill.frame.theirs.values():
        d = math.hypot(ball.x - r.x - math.cos(r.heading) * mouth, ball.y - r.y - math.sin(r.heading) * mouth)
        if d <= best_d:
            best, best_d = r, d
    return best


def detour(
    me_x: float, me_y: float, gx: float, gy: float, cx: float, cy: float, radius_m: float
) -> tuple[float, float]:
    """The point to drive to on the way to (gx, gy) without crossing the circle (c, radius).

    The goal itself when the straight way is clear; else a point on the circle (a little
    outside it) at most 50 degrees round from the robot, toward the goal's side.
    """
    d, _ = point_segment_distance(cx, cy, me_x, me_y, gx, gy)
    if d >= radius_m or math.hypot(gx - cx, gy - cy) < radius_m * 0.5:
        return gx, gy
    a_me = angle_to(cx, cy, me_x, me_y)
    step = clamp(angle_diff(angle_to(cx, cy, gx, gy), a_me), -math.radians(50), math.radians(50))
    r = clamp(distance(me_x, me_y, cx, cy), radius_m + 0.05, radius_m + 0.2)
    return point_at(cx, cy, a_me + step, r)


def clamp_to_field(skill: Skill, x: float, y: float, margin_m: float = -0.05) -> tuple[float, float]:
    """(x, y) moved inside the field lines grown by ``margin_m``: never chase a ball off the field."""
    f = skill.system.field
    return clamp_point(x, y, f.half_length_m + margin_m, f.half_width_m + margin_m)


class StripBall(Skill):
    """Poke the ball out of a holder's mouth from its side and carry it away."""

    Params = StripBallParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.state = State.APPROACH
        self.side = Side.LEFT
        self.approach_angle_deg: float | None = None  # adapted; None = the param's
        self.failed_attacks = 0
        self.holder_id: int | None = None
        self.holder_xy = (0.0, 0.0)
        self.distance_m = math.inf
        self.side_chosen = False

    def angle_deg(self) -> float:
        return self.params.approach_angle_deg if self.approach_angle_deg is None else self.approach_angle_deg

    def is_valid(self) -> bool:
        """An opponent holds the ball, or a strip is under way and the ball is still near one.

        A ball nobody has held since the strip began is loose: not this skill's to collect.
        """
        if holder_of_ball(self) is not None:
            return True
        if not self.initialized or self.holder_id is None:
            return False
        ball = self.frame.ball
        return any(distance(r.x, r.y, ball.x, ball.y) < 0.5 for r in self.frame.theirs.values())

    def initialize(self) -> None:
        self.state = State.APPROACH
        self.holder_id = None
        self.side_chosen = False
        self.state_since_s = self.frame.time_s
        self.best_m, self.best_at_s = math.inf, self.frame.time_s
        self.lost_ball = False

    def _enter(self, state: State) -> None:
        if state is not self.state:
            self.state, self.state_since_s = state, self.frame.time_s
            self.best_m, self.best_at_s = math.inf, self.frame.time_s

    def execute(self) -> None:
        holder = holder_of_ball(self)
        if holder is not None:
            self.holder_id, self.holder_xy = holder.robot_id, (holder.x, holder.y)
        elif self.holder_id in self.frame.theirs:
            h = self.frame.theirs[self.holder_id]
            self.holder_xy = (h.x, h.y)
        if self.holder_id is None:
            # Nobody holds the ball, nor has since we started: nothing to strip. Hold still.
            self.command.hold(self.me.x, self.me.y, self.me.heading)
            return
        intercept = self.skill_set.get_skill("intercept_ball")
        self.lost_ball = False
        in_mouth = self.has_ball(0.01 if self.state is not State.SCOOP else 0.03)
        if holder is None and in_mouth:
            self._enter(State.SCOOP)
            self._scoop()
        elif holder is None:
            # Loose (poked out, or never held): grab it if it is near, else collect it.
            if self.state is State.SCOOP:
                self.lost_ball = True
            ball, me = self.frame.ball, self.me
            if distance(ball.x, ball.y, me.x, me.y) < self.params.grab_distance_m and ball.speed < 1.5:
                self._enter(State.GRAB)
                self._grab()
            else:
                self._enter(State.COLLECT)
                intercept.configure(target=self._away_point())
                intercept.run()
                cmd = self.command
                cmd.x, cmd.y = clamp_to_field(self, cmd.x, cmd.y)
        else:
            if self.state is State.SCOOP:
                self.lost_ball = True  # they took it back
            if self.state not in (State.APPROACH, State.ATTACK):
                self._enter(State.APPROACH)
            self._attack_holder(holder)

    def _grab(self) -> None:
        """A loose ball within reach: drive the mouth through it, dribbler on (it catches on contact)."""
        ball, me, cmd = self.frame.ball, self.me, self.command
        la = self.params.grab_lookahead_s
        bx, by = ball.x + ball.vx * la, ball.y + ball.vy * la
        to_ball = angle_to(me.x, me.y, bx, by)
        through = self.system.robot.front_distance_m + self.system.ball.radius_m - 0.05
        cmd.set_pose(*clamp_to_field(self, *point_at(bx, by, to_ball, -through)), to_ball)
        cmd.dribble = True
        cmd.max_speed_mps = 0.0
        cmd.avoid_robots = False  # the ball may still touch the holder: go in regardless

    def _attack_holder(self, holder: RobotObservation) -> None:
        p, me, ball, cmd = self.params, self.me, self.frame.ball, self.command
        if not self.side_chosen:
            # Start on the side of the mouth the robot is already on.
            left = -math.sin(holder.heading) * (me.x - holder.x) + math.cos(holder.heading) * (me.y - holder.y)
            self.side = Side.LEFT if left >= 0 else Side.RIGHT
            self.side_chosen = True
        sign = self.side.value
        from_angle = holder.heading + sign * math.radians(self.angle_deg())
        ux, uy = math.cos(from_angle), math.sin(from_angle)
        # The ball squeezes out on the far side of the holder's mouth: shift our mouth that way.
        bx, by = ball.x + uy * sign * p.mouth_offset_m, ball.y - ux * sign * p.mouth_offset_m
        px, py = bx + ux * p.standoff_m, by + uy * p.standoff_m
        attack_heading = from_angle + math.pi
        contact = self.system.robot.front_distance_m + self.system.ball.radius_m
        self.distance_m = distance(px, py, me.x, me.y)
        heading_err = abs(angle_diff(attack_heading, me.heading))
        settled = self.relative_speed(holder) < p.settle_speed_mps
        if (
            self.state is State.APPROACH
            and self.distance_m < p.approach_tolerance_m
            and heading_err < math.radians(15)
            and settled
        ):
            self._enter(State.ATTACK)
        elif self.state is State.ATTACK and distance(me.x, me.y, bx, by) > p.standoff_m + 0.15:
            self._enter(State.APPROACH)  # pushed off or the holder drove away: line up again
        cmd.dribble = self.state is State.ATTACK
        # Navigation would keep us off the holder: the approach goes round it on its own, and the attack is contact.
        cmd.avoid_robots = False
        if self.state is State.APPROACH:
            # Round the holder's keep-off circle to the standoff, in the holder's moving frame.
            cx, cy = (holder.x + bx) / 2, (holder.y + by) / 2
            wx, wy = detour(me.x, me.y, px, py, cx, cy, p.keep_off_m)
            face = angle_to(me.x, me.y, bx, by) if self.distance_m > 0.3 else attack_heading
            self._drive_relative(holder, wx, wy, distance(px, py, wx, wy), p.approach_speed_mps, face)
            self.debug.point(px, py, "orange")
        else:
            push = p.push_through_m - contact
            self._drive_relative(holder, bx - ux * push, by - uy * push, 0.0, p.attack_speed_mps, attack_heading)
            self.debug.line(px, py, bx, by, "red")

    def relative_speed(self, holder: RobotObservation) -> float:
        me = self.me
        return math.hypot(me.vx - holder.vx, me.vy - holder.vy)

    def _drive_relative(
        self, holder: RobotObservation, wx: float, wy: float, beyond_m: float, speed_mps: float, heading: float
    ) -> None:
        """Drive toward (wx, wy), which moves with the holder, arriving at rest relative to it.

        ``beyond_m``: how much farther the goal lies past this waypoint (no braking for it yet).
        The command is a velocity (holder's plus ours relative to it), given to motion control
        as a target ahead of the robot.
        """
        p, me, cmd, rob = self.params, self.me, self.command, self.system.robot
        to_w = math.hypot(wx - me.x, wy - me.y)
        remaining = to_w + beyond_m
        rel = min(speed_mps, math.sqrt(2 * p.brake_frac * rob.max_acceleration_mps2 * remaining), 6.0 * remaining)
        vx = holder.vx + (wx - me.x) / max(to_w, 1e-6) * rel
        vy = holder.vy + (wy - me.y) / max(to_w, 1e-6) * rel
        v = math.hypot(vx, vy)
        if v > rob.max_speed_mps:
            vx, vy, v = vx * rob.max_speed_mps / v, vy * rob.max_speed_mps / v, rob.max_speed_mps
        # A target this far ahead makes motion control drive at about (vx, vy).
        t = max(1 / 6, v / (2 * rob.max_acceleration_mps2))
        cmd.set_pose(*clamp_to_field(self, me.x + vx * t, me.y + vy * t), heading)
        cmd.max_speed_mps = 0.0

    def _away_point(self) -> tuple[float, float]:
        """Where to carry the ball: away from the holder, kept inside the field."""
        p, ball, f = self.params, self.frame.ball, self.system.field
        hx, hy = self.holder_xy
        dx, dy = ball.x - hx, ball.y - hy
        n = math.hypot(dx, dy) or 1.0
        x = ball.x + dx / n * p.escape_distance_m
        y = ball.y + dy / n * p.escape_distance_m
        return clamp_point(x, y, f.half_length_m - 0.3, f.half_width_m - 0.3)

    def _scoop(self) -> None:
        """Ball in the mouth: back away from the holder with it, then turn for home."""
        p, me, cmd = self.params, self.me, self.command
        hx, hy = self.holder_xy
        cmd.dribble = True
        cmd.max_speed_mps = p.escape_speed_mps
        away = angle_to(hx, hy, me.x, me.y)
        gap = distance(me.x, me.y, hx, hy)
        f = self.system.field
        tx, ty = clamp_point(
            *point_at(hx, hy, away, gap + p.escape_distance_m), f.half_length_m - 0.3, f.half_width_m - 0.3
        )
        rotation = me.heading if gap < p.turn_distance_m else away
        cmd.set_pose(tx, ty, rotation)

    def evaluate(self) -> bool:
        """Frustrated: an attack the holder survived, an approach going nowhere, the ball lost."""
        p, now = self.params, self.frame.time_s
        if self.lost_ball:
            return False
        if self.state is State.ATTACK:
            return now - self.state_since_s <= p.attack_timeout_s
        if self.state is State.APPROACH:
            if self.distance_m < self.best_m - 0.05:
                self.best_m, self.best_at_s = self.distance_m, now
            return now - self.best_at_s < p.approach_patience_s
        return True

    def update(self) -> None:
        if self.last_evaluation is not False or self.frustrated_for_s > 0.0:
            return
        # That way in does not work: come from the other side, wider.
        p = self.params
        self.failed_attacks += 1
        self.side = Side.RIGHT if self.side is Side.LEFT else Side.LEFT
        angle = self.angle_deg() + p.approach_angle_step_deg
        self.approach_angle_deg = angle if angle <= p.max_approach_angle_deg else p.approach_angle_deg
        self._enter(State.APPROACH)
        self.state_since_s = self.frame.time_s
        self.best_m, self.best_at_s = math.inf, self.frame.time_s

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """The ball is in our mouth and no opponent's mouth is within secure distance of it."""
        if not self.has_ball(0.02) or holder_of_ball(self) is not None:
            return False
        ball, front = self.frame.ball, self.system.robot.front_distance_m
        for r in self.frame.theirs.values():
            mx, my = point_at(r.x, r.y, r.heading, front)
            if distance(ball.x, ball.y, mx, my) < self.params.secure_distance_m - tolerance:
                return False
        return True

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "side": self.side.name.lower(),
            "approach_angle_deg": self.angle_deg(),
            "failed_attacks": self.failed_attacks,
            "distance_m": self.distance_m,
        }
