"""Mark: shadow an opponent to deny it a pass.

After the 2002 system's PassBlockSkill: it runs ``simple_screen`` between the marked opponent
and the ball, here at a marking distance of its own (close to the opponent, on the pass
line). When a pass is on its way toward the opponent (or where a running opponent can get to
by the time the ball does), it leaves the screen and steps onto the ball's path, between the
ball and the opponent, facing the ball with the dribbler on.

``evaluate`` is frustrated when the opponent keeps more separation from the marker than the
marking distance allows, for too long, while the marker is not closing in on it (it is getting
free for a pass; coming from afar is not that); ``update`` then tightens the marking distance,
so the marker stays closer to it.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, clamp, distance, in_frame, param

CLOSING_M = 0.002  # the separation shrank by more than this since the clock started: we are closing in


@dataclass(frozen=True)
class MarkParams:
    mark_distance_m: float = param(
        doc="stays this far from the opponent's centre, toward the ball", min=0.18, max=2.0, step=0.01
    )
    min_mark_distance_m: float = param(doc="tightening never brings it closer than this", min=0.18, max=2.0, step=0.01)
    tighten_frac: float = param(
        doc="the marking distance is multiplied by this after each frustration", min=0.3, max=1.0, step=0.05
    )
    separation_m: float = param(
        doc="this much further from the opponent than the marking distance is separated", min=0.02, max=2.0, step=0.01
    )
    patience_s: float = param(doc="frustrated after being separated this long", min=0.1, max=5.0, step=0.1)
    pass_speed_mps: float = param(
        doc="a ball this fast is a pass if its path runs near the opponent", min=0.2, max=5.0, step=0.05
    )
    pass_lane_m: float = param(
        doc="a path passing this close to the opponent's centre is a pass to it", min=0.05, max=1.5, step=0.01
    )
    block_margin_m: float = param(
        doc="blocks at least this far in front of the opponent (beyond both radii)", min=0.0, max=1.0, step=0.01
    )
    max_lead_s: float = param(
        doc="a running opponent reaches a pass this long ahead at most (widens the lane)", min=0.0, max=3.0, step=0.05
    )


class State(enum.Enum):
    MARK = "mark"  # simple_screen between the opponent and the ball
    BLOCK = "block"  # a pass is on: on its path, in front of the opponent


class Mark(Skill):
    """Stay close to an opponent, on the line from the ball, and cut out passes to it."""

    Params = MarkParams

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.opponent_id = 0
        self.mark_distance_m: float | None = None  # adapted; None = the param's
        self.state = State.MARK
        self.tightenings = 0
        self.separation = 0.0
        self.closest: float | None = None  # the separation when the patience clock last (re)started

    def configure(self, *, opponent_id: int = 0) -> None:
        """``opponent_id``: their robot to mark."""
        self.opponent_id = int(opponent_id)

    def current_mark_distance_m(self) -> float:
        return self.params.mark_distance_m if self.mark_distance_m is None else self.mark_distance_m

    def is_valid(self) -> bool:
        return self.opponent_id in self.frame.theirs

    def initialize(self) -> None:
        self.state = State.MARK
        self.separated_since_s: float | None = None
        self.closest = None

    def pass_path(self) -> tuple[float, float, float] | None:
        """(unit velocity x, y, distance along it to the opponent) if a pass heads to it.

        A pass leads a running opponent: the ball's path counts as a pass to it when it comes
        within the pass lane of where the opponent can run by the time the ball is level with it.
        """
        ball, p = self.frame.ball, self.params
        opp = self.frame.theirs[self.opponent_id]
        speed = ball.speed
        if speed < p.pass_speed_mps:
            return None
        ux, uy = ball.vx / speed, ball.vy / speed
        along, left = in_frame(opp.x, opp.y, ball.x, ball.y, ux, uy)
        reach_m = math.hypot(opp.vx, opp.vy) * min(max(along, 0.0) / speed, p.max_lead_s)
        if along <= 0.0:
            return None
        # A pass once read stays one while it is fast and short of the opponent (a runner that
        # turns at the end of its run does not call the block off).
        if self.state is not State.BLOCK and abs(left) > p.pass_lane_m + reach_m:
            return None
        return ux, uy, along

    def execute(self) -> None:
        p, me, ball, cmd = self.params, self.me, self.frame.ball, self.command
        if self.opponent_id not in self.frame.theirs:
            cmd.set_pose(me.x, me.y, angle_to(me.x, me.y, ball.x, ball.y))
            return
        opp = self.frame.theirs[self.opponent_id]
        screen = self.skill_set.get_skill("simple_screen")
        self.separation = distance(opp.x, opp.y, me.x, me.y) - self.current_mark_distance_m()
        lane = self.pass_path()
        if lane is None:
            if self.state is State.BLOCK:
                screen.uninitialize()
            self.state = State.MARK
            screen.configure(opponent_id=self.opponent_id, distance_m=self.current_mark_distance_m())
            screen.run()
            return
        # The pass is on: onto its path, straight across, but in front of the opponent.
        if self.state is State.MARK:
            screen.uninitialize()
        self.state = State.BLOCK
        ux, uy, to_opp = lane
        rob = self.system.robot.radius_m
        along, _ = in_frame(me.x, me.y, ball.x, ball.y, ux, uy)
        along = clamp(along, 0.0, to_opp - 2 * rob - p.block_margin_m)
        tx, ty = ball.x + ux * along, ball.y + uy * along
        cmd.set_pose(tx, ty, math.atan2(-uy, -ux))
        cmd.max_speed_mps = 0.0
        cmd.dribble = True
        self.debug.line(ball.x, ball.y, tx, ty, "red")

    def evaluate(self) -> bool:
        """Frustrated when the opponent has kept too much separation for too long (not while we close in)."""
        if self.state is State.BLOCK or self.separation <= self.params.separation_m:
            self.separated_since_s = None
            return True
        if self.separated_since_s is None or self.separation < self.closest - CLOSING_M:
            # Separated, or still closing in on it: the patience clock starts again.
            self.separated_since_s, self.closest = self.frame.time_s, self.separation
        return self.frame.time_s - self.separated_since_s < self.params.patience_s

    def update(self) -> None:
        if self.last_evaluation is False:
            # It is getting free: mark tighter.
            p = self.params
            self.tightenings += 1
            self.mark_distance_m = max(self.current_mark_distance_m() * p.tighten_frac, p.min_mark_distance_m)
            self.separated_since_s, self.closest = self.frame.time_s, self.separation

    def is_finished(self, tolerance: float = 0.0) -> bool:
        """Marking: screening the opponent from the ball, within the separation allowed."""
        screen = self.skill_set.get_skill("simple_screen")
        return (
            self.state is State.MARK
            and self.separation <= self.params.separation_m + tolerance
            and screen.is_finished(tolerance)
        )

    def exposed_values(self) -> dict[str, float | str | bool]:
        return {
            "mark_distance_m": self.current_mark_distance_m(),
            "separation_m": self.separation,
            "tightenings": self.tightenings,
        }
