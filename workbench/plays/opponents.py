"""Opponent behaviours for skill plays: simple, deterministic, driven like our robots.

They see the true world (they are the test's scenery, not players under test) and write a
Destination that the same motion control executes.
"""

from __future__ import annotations

import math

from workbench.model.destination import Destination
from workbench.model.system import SystemParams
from workbench.model.world import BallState, RobotState
from workbench.plays.play import Behaviour, RobotSetup

__all__ = ["Opponent"]


class Opponent:
    """One opponent robot of a play: its setup (behaviour, path, speed...), its own Destination,
    and the little state its behaviour keeps (the next waypoint, whether it has kicked, the x a
    guard holds). The runner calls ``decide`` once a frame, before motion control."""

    def __init__(self, setup: RobotSetup, system: SystemParams, *, target: tuple[float, float] | None = None) -> None:
        self.setup = setup
        self.field = system.field
        self.radius_m = system.robot.radius_m
        self.contact_m = system.robot.front_distance_m + system.ball.radius_m
        self.target = target
        self.destination = Destination()
        self._waypoint = 0
        self.kicked = False
        self._guard_x: float | None = None  # guard: the x it holds (where it started)
        # Only these behaviours look at ``holds_ball``: the others need not be told.
        self.needs_holds_ball = setup.behaviour in (Behaviour.KICK_TO, Behaviour.HOLD_BALL)

    def decide(self, me: RobotState, ball: BallState, *, holds_ball: bool, time_s: float) -> Destination:
        """This frame's Destination for the behaviour, from the true world."""
        d, s, f = self.destination, self.setup, self.field
        face_ball = math.atan2(ball.y - me.y, ball.x - me.x)
        d.max_speed_mps = s.speed_mps
        d.dribble = False
        goal_x = f.half_length_m  # opponents defend the goal at +x
        match s.behaviour:
            case Behaviour.STATIC:
                d.set_pose(me.x, me.y, me.heading)
            case Behaviour.PATH:
                tx, ty = self._next_waypoint(me)
                d.set_pose(tx, ty, face_ball)
            case Behaviour.CHASE_BALL:
                dist = math.hypot(ball.x - me.x, ball.y - me.y)
                stop = self.radius_m + 0.03
                k = max(dist - stop, 0.0) / dist if dist > 1e-6 else 0.0
                d.set_pose(me.x + (ball.x - me.x) * k, me.y + (ball.y - me.y) * k, face_ball)
            case Behaviour.GOALIE:
                half = f.goal_width_m / 2 - self.radius_m
                x = goal_x - self.radius_m - 0.02
                d.set_pose(x, max(-half, min(half, ball.y)), math.pi)
            case Behaviour.BLOCK:
                gx, gy = goal_x, 0.0
                dx, dy = gx - ball.x, gy - ball.y
                n = math.hypot(dx, dy) or 1.0
                t = min(s.distance_m, n)
                d.set_pose(ball.x + dx / n * t, ball.y + dy / n * t, face_ball)
            case Behaviour.KICK_TO:
                self._kick_to(me, ball, holds_ball, time_s)
            case Behaviour.GUARD:
                self._guard(me, ball, face_ball)
            case Behaviour.HOLD_BALL:
                d.dribble = True
                if holds_ball:
                    if s.path:
                        tx, ty = self._next_waypoint(me)
                        d.set_pose(
                            tx,
                            ty,
                            math.atan2(ty - me.y, tx - me.x) if math.hypot(tx - me.x, ty - me.y) > 0.1 else me.heading,
                        )
                    else:
                        d.set_pose(me.x, me.y, me.heading)
                else:
                    d.set_pose(
                        ball.x - math.cos(face_ball) * self.contact_m,
                        ball.y - math.sin(face_ball) * self.contact_m,
                        face_ball,
                    )
        return d

    def _guard(self, me: RobotState, ball: BallState, face_ball: float) -> None:
        """Hold the starting x; slide across to where the ball-to-goal line crosses it (level
        with the ball once the ball is past that x)."""
        if self._guard_x is None:
            self._guard_x = me.x
        gx, goal_x = self._guard_x, self.field.half_length_m
        y = ball.y
        if ball.x < gx and goal_x - ball.x > 1e-6:
            y = ball.y * (goal_x - gx) / (goal_x - ball.x)  # on the line from the ball to (goal_x, 0)
        half = self.field.half_width_m - self.radius_m
        self.destination.set_pose(gx, max(-half, min(half, y)), face_ball)

    def _next_waypoint(self, me: RobotState) -> tuple[float, float]:
        path = self.setup.path
        tx, ty = path[self._waypoint]
        if math.hypot(tx - me.x, ty - me.y) < 0.05:
            self._waypoint = (self._waypoint + 1) % len(path)
            tx, ty = path[self._waypoint]
        return tx, ty

    def _kick_to(self, me: RobotState, ball: BallState, holds_ball: bool, time_s: float) -> None:
        """Wait, line up behind the ball toward the target, kick once, then stand."""
        d, s = self.destination, self.setup
        assert self.target is not None
        if self.kicked or time_s < s.wait_s:
            d.set_pose(me.x, me.y, me.heading)
            return
        tx, ty = self.target
        aim = math.atan2(ty - ball.y, tx - ball.x)
        ux, uy = math.cos(aim), math.sin(aim)
        d.set_pose(ball.x - ux * self.contact_m, ball.y - uy * self.contact_m, aim)
        if holds_ball and abs(math.remainder(aim - me.heading, math.tau)) < math.radians(3):
            d.kick(s.kick_speed_mps)
            self.kicked = True
