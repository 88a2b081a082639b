"""Motion control and trajectory estimates.

Motion control turns a robot's :class:`Destination` into a :class:`RobotCommand` each frame:
a time-optimal (bang-bang) approach to the target pose, clipped to the robot's speed and
acceleration limits, in the robot's own frame. The trajectory helpers answer the question
skills ask most (the seed's intercept does): how long until this robot can be there?
"""

from __future__ import annotations

import math
from collections import deque

from workbench.destination import Destination
from workbench.geometry import wrap_angle
from workbench.system import RobotConstants
from workbench.vision import RobotObservation
from workbench.world import RobotCommand

__all__ = ["MotionController", "time_to_distance", "time_to_reach"]

# Proportional gains close to the target, where sqrt(2 a d) would overshoot in one frame.
_POSITION_GAIN_PER_S = 6.0
_ANGLE_GAIN_PER_S = 8.0
_ARRIVED_M = 0.002


class MotionController:
    """One robot's motion control; keeps the last command to limit acceleration.

    Vision shows where the robot was ``latency_frames`` ago. Like a real team's controller,
    it predicts the robot's pose across that delay from the commands it sent since, so it
    brakes on where the robot is, not where it was.
    """

    __slots__ = ("limits", "vx", "vy", "w", "command", "_sent", "_latency_frames")

    def __init__(self, limits: RobotConstants, *, latency_frames: int = 0) -> None:
        self.limits = limits
        self.vx = self.vy = self.w = 0.0
        self.command = RobotCommand()
        self._latency_frames = latency_frames
        self._sent: deque[tuple[float, float, float]] = deque(maxlen=max(latency_frames, 1))

    def reset(self) -> None:
        self.vx = self.vy = self.w = 0.0
        self._sent.clear()

    def control(self, robot: RobotObservation, dest: Destination, dt: float) -> RobotCommand:
        """The command for this frame; consumes the Destination's one-shot kick."""
        x, y, heading = robot.x, robot.y, robot.heading
        if self._latency_frames:
            for vx, vy, w in self._sent:
                x, y, heading = x + vx * dt, y + vy * dt, heading + w * dt
        lim = self.limits
        v_max = lim.max_speed_mps if dest.max_speed_mps <= 0 else min(dest.max_speed_mps, lim.max_speed_mps)
        a_max = lim.max_acceleration_mps2
        ex, ey = dest.x - x, dest.y - y
        dist = math.hypot(ex, ey)
        if dist < _ARRIVED_M:
            want_x = want_y = 0.0
        else:
            # Speed from which we can still stop in the remaining distance (one frame early).
            speed = min(v_max, math.sqrt(2 * a_max * max(dist - a_max * dt * dt, 0.0)), _POSITION_GAIN_PER_S * dist)
            want_x, want_y = ex / dist * speed, ey / dist * speed
        dvx, dvy = want_x - self.vx, want_y - self.vy
        dv = math.hypot(dvx, dvy)
        if dv > a_max * dt:
            dvx, dvy = dvx / dv * a_max * dt, dvy / dv * a_max * dt
        self.vx += dvx
        self.vy += dvy

        w_max, alpha = lim.max_angular_speed_radps, lim.max_angular_acceleration_radps2
        err = wrap_angle(dest.rotation - heading)
        want_w = math.copysign(
            min(w_max, math.sqrt(2 * alpha * abs(err)), _ANGLE_GAIN_PER_S * abs(err)), err
        )
        dw = want_w - self.w
        self.w += max(-alpha * dt, min(alpha * dt, dw))

        if self._latency_frames:
            self._sent.append((self.vx, self.vy, self.w))
        # The robot turns its command with its true heading: convert with the best guess of it.
        c, s = math.cos(heading), math.sin(heading)
        cmd = self.command
        cmd.forward_mps = c * self.vx + s * self.vy
        cmd.left_mps = -s * self.vx + c * self.vy
        cmd.angular_radps = self.w
        cmd.dribble = dest.dribble
        cmd.kick_speed_mps = dest.kick_speed_mps
        cmd.chip = dest.chip
        dest.kick_speed_mps = 0.0
        dest.chip = False
        return cmd


def time_to_distance(distance_m: float, speed_mps: float, max_speed_mps: float, max_accel_mps2: float) -> float:
    """Least time to cover ``distance_m`` (>= 0) along a line, starting at ``speed_mps``.

    ``speed_mps`` is the starting speed along the line (negative: moving away). Bang-bang with
    a speed cap, arriving at any speed (as an intercept wants).
    """
    a, v_max = max_accel_mps2, max_speed_mps
    t = 0.0
    d = distance_m
    v = speed_mps
    if v < 0:  # first brake to zero, which carries us further away
        t += -v / a
        d += v * v / (2 * a)
        v = 0.0
    v = min(v, v_max)
    # Accelerate to v_max, then cruise.
    t_acc = (v_max - v) / a
    d_acc = (v + v_max) / 2 * t_acc
    if d_acc >= d:
        # Reach d while still accelerating: d = v t + a t^2 / 2.
        return t + (-v + math.sqrt(v * v + 2 * a * d)) / a
    return t + t_acc + (d - d_acc) / v_max


def time_to_reach(robot: RobotObservation, x: float, y: float, limits: RobotConstants) -> float:
    """Estimated time for ``robot`` to reach (x, y) under its limits, from its current velocity.

    The velocity along the line to the target helps or hurts; the part across it must be
    braked away, which is taken as happening at the same time.
    """
    dx, dy = x - robot.x, y - robot.y
    d = math.hypot(dx, dy)
    if d < 1e-9:
        return 0.0
    ux, uy = dx / d, dy / d
    along = robot.vx * ux + robot.vy * uy
    across = abs(-robot.vx * uy + robot.vy * ux)
    t = time_to_distance(d, along, limits.max_speed_mps, limits.max_acceleration_mps2)
    return max(t, across / limits.max_acceleration_mps2)
