"""Opponent behaviours for skill plays: simple, deterministic, driven like our robots.

They see the true world (they are the test's scenery, not players under test) and write a
Destination that the same motion control executes.
"""

from __future__ import annotations

import math

from workbench.destination import Destination
from workbench.field import FieldGeometry
from workbench.play import Behaviour, RobotSetup
from workbench.world import BallState, RobotState

__all__ = ["Opponent"]


class Opponent:
    def __init__(self, setup: RobotSetup, field: FieldGeometry, robot_radius_m: float) -> None:
        self.setup = setup
        self.field = field
        self.radius_m = robot_radius_m
        self.destination = Destination()
        self._waypoint = 0

    def decide(self, me: RobotState, ball: BallState) -> Destination:
        d, s, f = self.destination, self.setup, self.field
        face_ball = math.atan2(ball.y - me.y, ball.x - me.x)
        d.max_speed_mps = s.speed_mps
        goal_x = f.half_length_m  # opponents defend the goal at +x
        match s.behaviour:
            case Behaviour.STATIC:
                d.set_pose(me.x, me.y, me.heading)
            case Behaviour.PATH:
                tx, ty = s.path[self._waypoint]
                if math.hypot(tx - me.x, ty - me.y) < 0.05:
                    self._waypoint = (self._waypoint + 1) % len(s.path)
                    tx, ty = s.path[self._waypoint]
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
        return d
