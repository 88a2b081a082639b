"""Motion control and trajectory estimates.

Motion control (:class:`MotionBatch`) turns every robot's :class:`Destination` into its drive
command each frame: a time-optimal (bang-bang) approach to the target pose, clipped to the
robot's speed and acceleration limits, in the robot's own frame. The trajectory helpers answer the question
skills ask most (the seed's intercept does): how long until this robot can be there?
"""

from __future__ import annotations

import math
import struct
from collections.abc import Sequence
from typing import Any

from workbench.model.system import RobotConstants
from workbench.runtime.vision import RobotObservation
from workbench.sim.native import ffi, lib

__all__ = ["MotionBatch", "time_to_distance", "time_to_reach"]

# Proportional gains close to the target, where sqrt(2 a d) would overshoot in one frame.
_POSITION_GAIN_PER_S = 6.0
_ANGLE_GAIN_PER_S = 8.0
_ARRIVED_M = 0.002  # closer than this, the robot is there: no translation
BRAKING_RESERVE = 1.25  # a braking estimate allows this much more than the acceleration limit
_hypot, _sqrt = math.hypot, math.sqrt


class MotionBatch:
    """Motion control of every robot of a session, once a frame, in one call.

    Each robot gets a time-optimal (bang-bang) approach to its Destination's pose, clipped to
    the robot's speed and acceleration limits (and the Destination's ``max_speed_mps``), with
    proportional gains close to the target. Vision shows where the robot was
    ``latency_frames`` ago; like a real team's controller, it predicts the robot's pose across
    that delay from the commands it sent since, so it brakes on where the robot is, not where
    it was. The controller keeps each robot's last commanded velocity to limit acceleration.

    The work is ``motion_control`` in ``native.c`` (:mod:`workbench.sim.native`). Each frame:
    :meth:`pack` every robot's observed pose and Destination into ``inputs`` at its
    ``offsets[i]``, then :meth:`run`, which writes forward, left and omega per robot (in
    ``keys`` order) into ``out``: the simulator's ``drive_commands``
    (:meth:`workbench.sim.physics.Simulator.step` drives them). Build it after the last robot
    is added to the simulator.
    """

    _INPUT = struct.Struct("7d")

    def __init__(
        self,
        keys: Sequence[object],
        limits: RobotConstants,
        *,
        latency_frames: int,
        dt: float,
        out: Any,
    ) -> None:
        self.keys = list(keys)
        self.index = {key: i for i, key in enumerate(self.keys)}
        n = len(self.keys)
        a_max, alpha = limits.max_acceleration_mps2, limits.max_angular_acceleration_radps2
        # The limits' products with the frame time, each computed once as the controller would.
        self._limits = ffi.new(
            "MotionLimits *",
            {
                "dt": dt,
                "v_max": limits.max_speed_mps,
                "a_max": a_max,
                "two_a": 2 * a_max,
                "a_dt": a_max * dt,
                "a_dt_dt": a_max * dt * dt,
                "w_max": limits.max_angular_speed_radps,
                "two_alpha": 2 * alpha,
                "alpha_dt": alpha * dt,
                "neg_alpha_dt": -alpha * dt,
                "position_gain": _POSITION_GAIN_PER_S,
                "angle_gain": _ANGLE_GAIN_PER_S,
                "arrived": _ARRIVED_M,
                "latency": latency_frames,
            },
        )
        self._inputs = ffi.new("double[]", 7 * n)
        self.inputs = ffi.buffer(self._inputs)
        self.offsets = [self._INPUT.size * i for i in range(n)]
        self.pack = self._INPUT.pack_into  # pack(inputs, offsets[i], x, y, heading, dest x, y, rotation, max speed)
        self._velocity = ffi.new("double[]", 3 * n)
        self._sent = ffi.new("double[]", max(3 * latency_frames * n, 1))
        self._sent_count = ffi.new("int[]", n)
        if len(out) != 3 * n:
            raise ValueError(f"out holds {len(out)} doubles, not 3 for each of {n} robots")
        self.out = out
        self._args = (self._limits, n, self._inputs, self._velocity, self._sent, self._sent_count, out)

    def run(self) -> None:
        """Motion control of every robot from the packed inputs, into ``out``."""
        lib.motion_control(*self._args)

    def reset(self, key: object) -> None:
        """The robot was moved by hand: it starts from rest, with no commands in flight."""
        i = self.index[key]
        self._velocity[3 * i : 3 * i + 3] = [0.0, 0.0, 0.0]
        self._sent_count[i] = 0

    def set_velocity(self, key: object, vx: float, vy: float, w: float) -> None:
        """Continue from this velocity (a restored recording), as if commanded last frame."""
        i = self.index[key]
        self._velocity[3 * i : 3 * i + 3] = [vx, vy, w]

    def velocity(self, key: object) -> tuple[float, float, float]:
        """The robot's last commanded velocity (global frame)."""
        i = self.index[key]
        v = self._velocity
        return v[3 * i], v[3 * i + 1], v[3 * i + 2]


def time_to_distance(
    distance_m: float,
    speed_mps: float,
    max_speed_mps: float,
    max_accel_mps2: float,
    *,
    final_speed_mps: float | None = None,
) -> float:
    """Least time to cover ``distance_m`` (>= 0) along a line, starting at ``speed_mps``.

    ``speed_mps`` is the starting speed along the line (negative: moving away). Bang-bang with
    a speed cap. ``final_speed_mps`` None: arriving at any speed (flying through); a number:
    arriving no faster than that (0: at rest), braking included (see :func:`_time_to_arrive`).
    """
    a, v_max = max_accel_mps2, max_speed_mps
    if final_speed_mps is not None:
        return _time_to_arrive(distance_m, speed_mps, final_speed_mps, v_max, a)
    t = 0.0
    d = distance_m
    v = speed_mps
    if v < 0:  # first brake to zero, which carries us further away
        t += -v / a
        d += v * v / (2 * a)
        v = 0.0
    if v_max < v:  # min(v, v_max)
        v = v_max
    # Accelerate to v_max, then cruise.
    t_acc = (v_max - v) / a
    d_acc = (v + v_max) / 2 * t_acc
    if d_acc >= d:
        # Reach d while still accelerating: d = v t + a t^2 / 2.
        return t + (-v + math.sqrt(v * v + 2 * a * d)) / a
    return t + t_acc + (d - d_acc) / v_max


def _time_to_arrive(d: float, v: float, v_final: float, v_max: float, a: float) -> float:
    """Least time to cover ``d`` >= 0 from speed ``v`` (negative: moving away), arriving at
    ``v_final`` or slower: accelerate, cruise at ``v_max`` if there is room, brake.

    A robot on its braking curve needs a little more than ``a`` now and then (motion control
    brakes from where it is seen, a frame late): up to ``BRAKING_RESERVE`` times ``a`` it is
    taken to brake that hard, so the estimate does not jump as the robot rides the curve. Faster
    still, it overshoots and comes back: stopping, then the way back from rest. Too short to
    reach ``v_final``, it accelerates all the way.
    """
    t = 0.0
    if v < 0:  # brake to zero first, which carries the robot further away
        t += -v / a
        d += v * v / (2 * a)
        v = 0.0
    if v_max < v:
        v = v_max
    vf = v_final if v_final < v_max else v_max
    if v > vf and (v * v - vf * vf) / (2 * a) > d:  # cannot brake in time at a
        hard = BRAKING_RESERVE * a
        if (v * v - vf * vf) / (2 * hard) <= d:  # it can, braking a little harder
            return t + 2 * d / (v + vf)
        # Overshoot braking that hard, and come back (the same time at the boundary: no jump).
        over = v * v / (2 * hard) - d
        return t + v / hard + _time_to_arrive(over, 0.0, vf, v_max, a)
    if v * v + 2 * a * d <= vf * vf:  # accelerating all the way stays at or under v_final
        return t + (-v + _sqrt(v * v + 2 * a * d)) / a
    peak2 = a * d + (v * v + vf * vf) / 2  # accelerate to the peak, brake to v_final: d in all
    if peak2 <= v_max * v_max:
        peak = _sqrt(peak2)
        return t + (peak - v) / a + (peak - vf) / a
    d_acc = (v_max * v_max - v * v) / (2 * a)
    d_dec = (v_max * v_max - vf * vf) / (2 * a)
    return t + (v_max - v) / a + (v_max - vf) / a + (d - d_acc - d_dec) / v_max


def time_to_reach(
    robot: RobotObservation,
    x: float,
    y: float,
    limits: RobotConstants,
    *,
    final_speed_mps: float | None = None,
) -> float:
    """Estimated time for ``robot`` to reach (x, y) under its limits, from its current velocity.

    The velocity along the line to the target helps or hurts; the part across it must be
    braked away, which is taken as happening at the same time. ``final_speed_mps`` None: the
    robot may fly through (x, y) at any speed; a number: it arrives no faster (0: at rest, as
    a robot that must stand there and receive), braking included.
    """
    dx, dy = x - robot.x, y - robot.y
    d = _hypot(dx, dy)
    if d < 1e-9:
        return 0.0
    ux, uy = dx / d, dy / d
    vx, vy = robot.vx, robot.vy
    v = vx * ux + vy * uy  # along the line
    across = abs(-vx * uy + vy * ux)
    a, v_max = limits.max_acceleration_mps2, limits.max_speed_mps
    if final_speed_mps is not None:
        t = _time_to_arrive(d, v, final_speed_mps, v_max, a)
        braking = across / a
        return braking if braking > t else t
    # time_to_distance(d, v, v_max, a) written out (skills call this in searches, many times
    # a frame): the same operations in the same order.
    t = 0.0
    if v < 0:
        t += -v / a
        d += v * v / (2 * a)
        v = 0.0
    if v_max < v:
        v = v_max
    t_acc = (v_max - v) / a
    d_acc = (v + v_max) / 2 * t_acc
    # Reach d while still accelerating (d = v t + a t^2 / 2), or accelerate, then cruise.
    t = t + (-v + _sqrt(v * v + 2 * a * d)) / a if d_acc >= d else t + t_acc + (d - d_acc) / v_max
    braking = across / a
    return braking if braking > t else t  # max(t, braking)
