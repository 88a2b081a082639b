"""Move to ball: arrive at the ball with the mouth on it, facing a target."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, param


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
    patience_s: float = param(doc="frustrated after this long without getting 2 cm closer", min=0.2, max=10.0, step=0.1)
    widen_step_m: float = param(
        doc="how much wider it goes around the ball after a frustration", min=0.0, max=0.3, step=0.01
    )


class State(enum.Enum):
    GO_BEHIND = "go behind"
    APPROACH = "approach"
    ARRIVED = "arrived"


# Bound once: reading an Enum member from its class is a slow lookup in Python 3.11.
GO_BEHIND, APPROACH, ARRIVED = State.GO_BEHIND, State.APPROACH, State.ARRIVED
ORBIT_BELOW_RAD = math.radians(150)  # orbit unless the ball is within this of straight behind
ORBIT_STEP_RAD = math.radians(60)
TAU = math.tau
# Bound once too: execute runs every frame on every robot that goes for the ball.
_atan2, _cos, _sin, _hypot, _remainder, _copysign = (
    math.atan2,
    math.cos,
    math.sin,
    math.hypot,
    math.remainder,
    math.copysign,
)


class MoveToBall(Skill):
    """Drive behind the ball on the line to the target, then onto it, mouth first."""

    Params = MoveToBallParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.target: tuple[float, float] | None = None
        self.state = GO_BEHIND
        self.extra_clearance_m = 0.0
        self.distance_m = math.inf
        rob, ball = self.system.robot, self.system.ball
        self._contact_m = rob.front_distance_m + ball.radius_m
        self._touch_m = rob.radius_m + ball.radius_m  # robot and ball centres when they touch
        self._their_goal = self.system.field.their_goal
        self._tolerances_of: MoveToBallParams | None = None
        self._tolerances = (0.0, 0.0, 0.0)

    def configure(self, *, target: tuple[float, float] | list[float] | None = None) -> None:
        """``target``: the point to face (default: the centre of their goal)."""
        self.target = None if target is None else (float(target[0]), float(target[1]))

    def aim(self) -> tuple[float, float]:
        return self.target if self.target is not None else self._their_goal

    def tolerances(self, p: MoveToBallParams) -> tuple[float, float, float]:
        """(align tolerance in radians, lateral tolerance, twice it) of these params."""
        if p is not self._tolerances_of:
            self._tolerances_of = p
            self._tolerances = (math.radians(p.align_tolerance_deg), p.lateral_tolerance_m, 2 * p.lateral_tolerance_m)
        return self._tolerances

    def initialize(self) -> None:
        self.state = GO_BEHIND
        self.extra_clearance_m = 0.0
        self.best_m = math.inf
        self.best_at_s = 0.0
        self.distance_m = math.inf

    def execute(self) -> None:
        p, me, ball = self.params, self.me, self.frame.ball
        # self.tolerances(p), without the call when the params are the same object as before.
        tolerances = self._tolerances if p is self._tolerances_of else self.tolerances(p)
        lookahead_s = p.ball_lookahead_s
        bx, by = ball.x + ball.vx * lookahead_s, ball.y + ball.vy * lookahead_s
        target = self.target
        tx, ty = target if target is not None else self._their_goal
        facing = _atan2(ty - by, tx - bx)
        ux, uy = _cos(facing), _sin(facing)
        contact = self._contact_m
        final_x, final_y = bx - ux * contact, by - uy * contact
        # Robot position in the ball's frame: along < 0 is behind the ball.
        mx, my = me.x, me.y
        rx, ry = mx - bx, my - by
        along, lateral = rx * ux + ry * uy, -rx * uy + ry * ux
        self.distance_m = _hypot(mx - final_x, my - final_y)
        self.along_m, self.lateral_m = along, lateral

        state = self.state
        if state is GO_BEHIND:
            if (
                along < -contact + 0.02
                and abs(lateral) < tolerances[1]
                and abs(_remainder(facing - me.heading, TAU)) < tolerances[0]
            ):
                state = APPROACH
        elif abs(lateral) > tolerances[2] or along > -contact + 0.04:
            state = GO_BEHIND
        if state is not GO_BEHIND:
            self.state = state  # is_finished does not read it, but a subclass's might
            state = ARRIVED if self.is_finished() else APPROACH
        self.state = state

        cmd = self.command
        cmd.dribble = False
        if state is GO_BEHIND:
            behind = p.behind_distance_m + self.extra_clearance_m
            gx, gy = bx - ux * behind, by - uy * behind
            # point_segment_distance(bx, by, mx, my, gx, gy), written out.
            dx, dy = gx - mx, gy - my
            length2 = dx * dx + dy * dy
            if length2 == 0:
                t = 0.0
            else:
                t = ((bx - mx) * dx + (by - my) * dy) / length2
                t = t if t < 1.0 else 1.0
                t = t if t > 0.0 else 0.0
            if _hypot(bx - (mx + t * dx), by - (my + t * dy)) < self._touch_m + 0.02:
                phi = _atan2(lateral, along)  # pi = straight behind the ball
                if abs(phi) < ORBIT_BELOW_RAD:
                    # The straight way would hit the ball: orbit it, 60 degrees at a time.
                    keep_off = self._touch_m + p.clearance_m + self.extra_clearance_m
                    step = _copysign(ORBIT_STEP_RAD, phi if phi != 0 else 1.0)
                    nxt = phi + step if abs(phi + step) < math.pi else _copysign(math.pi, phi)
                    ca, sa = _cos(nxt) * keep_off, _sin(nxt) * keep_off
                    gx, gy = bx + ux * ca - uy * sa, by + uy * ca + ux * sa
                    self.debug.point(gx, gy, "orange")
            cmd.x, cmd.y, cmd.rotation = gx, gy, facing
            cmd.max_speed_mps = 0.0
        else:
            cmd.x, cmd.y, cmd.rotation = final_x, final_y, facing
            cmd.max_speed_mps = p.approach_speed_mps
        self.debug.line(bx, by, tx, ty, "yellow")

    def evaluate(self) -> bool:
        if self.is_finished():
            return True
        t = self.timer.elapsed_s()
        distance_m = self.distance_m
        if distance_m < self.best_m - 0.02:
            self.best_m, self.best_at_s = distance_m, t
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
        me, target = self.me, self.target
        tx, ty = target if target is not None else self._their_goal
        facing = _atan2(ty - me.y, tx - me.x)
        return abs(_remainder(facing - me.heading, TAU)) < self.tolerances(self.params)[0]

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "distance_m": self.distance_m,
            "along_m": getattr(self, "along_m", 0.0),
            "lateral_m": getattr(self, "lateral_m", 0.0),
            "extra_clearance_m": self.extra_clearance_m,
        }
