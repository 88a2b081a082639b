"""Mark: shadow an opponent to deny it a pass.

After the 2002 system's PassBlockSkill: it runs ``simple_screen`` between the marked opponent
and the ball, here at a marking distance of its own (close to the opponent, on the pass
line). When a pass is on its way toward the opponent (or where a running opponent can get to
at its pace by the time the ball does), it leaves the screen and steps onto the ball's path,
between the ball and the opponent, facing the ball with the dribbler on: straight across if it
gets there in time, else at the first point of the path it reaches before the ball (the
trajectory estimate, ``time_to_reach``); late everywhere, it aims past the path so it crosses
it moving instead of braking short of it.

``evaluate`` is frustrated when the opponent keeps more separation from the marker than the
marking distance allows, for too long, while the marker is not closing in on it (it is getting
free for a pass; coming from afar is not that); ``update`` then tightens the marking distance,
so the marker stays closer to it.
"""

from __future__ import annotations

import collections
import enum
import math
from dataclasses import dataclass

from workbench.api import Skill, angle_to, clamp, distance, in_frame, param, time_to_reach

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
        doc="a running opponent reaches a pass this long ahead at most (widens the lane; its pace is over this long)",
        min=0.0,
        max=3.0,
        step=0.05,
    )
    block_lead_s: float = param(
        doc="blocks at a point of the pass's path it covers this long before the ball", min=0.0, max=1.0, step=0.01
    )
    cover_m: float = param(
        doc="a pass this close to the robot's centre is blocked by its body", min=0.0, max=0.11, step=0.01
    )
    lunge_m: float = param(
        doc="late for the block, aims this far past the pass's path (crosses it moving)", min=0.0, max=0.5, step=0.01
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
        self.speeds: collections.deque[tuple[float, float]] = collections.deque()  # (time, opponent speed)
        self.pace_mps = 0.0
        self.separated_since_s: float | None = None
        self.closest = None

    def track_pace(self, speed_mps: float) -> None:
        """The opponent's pace: the fastest it ran within the last ``max_lead_s``."""
        now = self.frame.time_s
        self.speeds.append((now, speed_mps))
        while now - self.speeds[0][0] > self.params.max_lead_s:
            self.speeds.popleft()
        self.pace_mps = max(speed for _, speed in self.speeds)

    def pass_path(self) -> tuple[float, float, float] | None:
        """(unit velocity x, y, distance along it to the opponent) if a pass heads to it.

        A pass leads a running opponent: the ball's path counts as a pass to it when it comes
        within the pass lane of where the opponent can run by the time the ball is level with it,
        at its pace (a runner turning at the end of its run is about to run again).
        """
        ball, p = self.frame.ball, self.params
        opp = self.frame.theirs[self.opponent_id]
        speed = ball.speed
        if speed < p.pass_speed_mps:
            return None
        ux, uy = ball.vx / speed, ball.vy / speed
        along, left = in_frame(opp.x, opp.y, ball.x, ball.y, ux, uy)
        reach_m = self.pace_mps * min(max(along, 0.0) / speed, p.max_lead_s)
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
        self.track_pace(math.hypot(opp.vx, opp.vy))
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
        # The pass is on: onto its path where it gets there before the ball, in front of the opponent.
        if self.state is State.MARK:
            screen.uninitialize()
        self.state = State.BLOCK
        ux, uy, to_opp = lane
        along, slack = self.block_along(ux, uy, to_opp - 2 * self.system.robot.radius_m - p.block_margin_m)
        tx, ty = ball.x + ux * along, ball.y + uy * along
        _, left = in_frame(me.x, me.y, ball.x, ball.y, ux, uy)
        if slack < p.block_lead_s and abs(left) > p.cover_m:
            # Late and not yet on it: aim past the path, to cross it moving rather than brake short of it.
            side = -1.0 if left > 0 else 1.0
            tx, ty = tx - uy * side * p.lunge_m, ty + ux * side * p.lunge_m
        cmd.set_pose(tx, ty, math.atan2(-uy, -ux))
        cmd.max_speed_mps = 0.0
        cmd.dribble = True
        self.debug.line(ball.x, ball.y, tx, ty, "red")

    def block_along(self, ux: float, uy: float, last_m: float) -> tuple[float, float]:
        """How far along the pass's path (unit ux, uy from the ball) to block, at most ``last_m``.

        Straight across from where the robot is when it covers that point ``block_lead_s``
        before the ball; else the first such point from the ball's side up to ``last_m``
        (farther along, the ball takes longer); else, late everywhere, the one it is least late
        for. Returns (along_m, slack_s): how long before the ball it covers that point.
        """
        me, ball, p = self.me, self.frame.ball, self.params
        here, _ = in_frame(me.x, me.y, ball.x, ball.y, ux, uy)
        here = clamp(here, 0.0, max(last_m, 0.0))
        steps = 10
        candidates = [here] + [max(last_m, 0.0) * i / steps for i in range(steps + 1)]
        best, best_slack = here, -math.inf
        for s_m in candidates:
            slack = self._ball_time_s(s_m) - self._time_to_cover(ball.x + ux * s_m, ball.y + uy * s_m)
            if slack >= p.block_lead_s:
                return s_m, slack
            if slack > best_slack:
                best, best_slack = s_m, slack
        return best, best_slack

    def _ball_time_s(self, s_m: float) -> float:
        """Time for the ball to roll s_m along its path (inf if it stops first)."""
        v, a = self.frame.ball.speed, self.system.ball.rolling_deceleration_mps2
        disc = v * v - 2 * a * s_m
        return math.inf if disc < 0 else (v - math.sqrt(disc)) / a

    def _time_to_cover(self, x: float, y: float) -> float:
        """Time for the robot to get (x, y) under its body (cover_m of its centre)."""
        me = self.me
        d = distance(x, y, me.x, me.y)
        if d > self.params.cover_m:
            x, y = x - (x - me.x) / d * self.params.cover_m, y - (y - me.y) / d * self.params.cover_m
        return time_to_reach(me, x, y, self.system.robot)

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
