"""Motion control and trajectory estimates.

Motion control turns a robot's :class:`Destination` into a :class:`RobotCommand` each frame:
a time-optimal (bang-bang) approach to the target pose, clipped to the robot's speed and
acceleration limits, in the robot's own frame. The trajectory helpers answer the question
skills ask most (the seed's intercept does): how long until this robot can be there?
"""

from __future__ import annotations

import ctypes
import math
import struct
from collections import deque
from collections.abc import Sequence

from workbench.model.destination import Destination
from workbench.model.geometry import TAU
from workbench.model.system import RobotConstants
from workbench.model.world import RobotCommand
from workbench.runtime.vision import RobotObservation

__all__ = ["MotionBatch", "MotionController", "time_to_distance", "time_to_reach"]

# Proportional gains close to the target, where sqrt(2 a d) would overshoot in one frame.
_POSITION_GAIN_PER_S = 6.0
_ANGLE_GAIN_PER_S = 8.0
_ARRIVED_M = 0.002
_PI = math.pi
_TAU = TAU
_hypot, _sqrt, _fmod, _copysign, _cos, _sin = math.hypot, math.sqrt, math.fmod, math.copysign, math.cos, math.sin


class MotionController:
    """One robot's motion control; keeps the last command to limit acceleration.

    Vision shows where the robot was ``latency_frames`` ago. Like a real team's controller,
    it predicts the robot's pose across that delay from the commands it sent since, so it
    brakes on where the robot is, not where it was.
    """

    __slots__ = (
        "limits", "vx", "vy", "w", "command", "_sent", "_latency_frames",
        "_derived_for", "_v_max", "_a_max", "_two_a", "_a_dt", "_a_dt_dt", "_w_max", "_two_alpha", "_alpha_dt",
        "_neg_alpha_dt",
    )  # fmt: skip

    def __init__(self, limits: RobotConstants, *, latency_frames: int = 0) -> None:
        self.limits = limits
        self.vx = self.vy = self.w = 0.0
        self.command = RobotCommand()
        self._latency_frames = latency_frames
        self._sent: deque[tuple[float, float, float]] = deque(maxlen=max(latency_frames, 1))
        self._derived_for: tuple[RobotConstants, float] | None = None

    def reset(self) -> None:
        self.vx = self.vy = self.w = 0.0
        self._sent.clear()

    def _derive(self, dt: float) -> None:
        """The limits' products with the frame time, computed once for this dt (each exactly
        as the per-frame expression would be: ``2 * a_max``, ``a_max * dt * dt``...)."""
        lim = self.limits
        a_max, alpha = lim.max_acceleration_mps2, lim.max_angular_acceleration_radps2
        self._derived_for = (lim, dt)
        self._v_max, self._a_max, self._two_a = lim.max_speed_mps, a_max, 2 * a_max
        self._a_dt, self._a_dt_dt = a_max * dt, a_max * dt * dt
        self._w_max, self._two_alpha = lim.max_angular_speed_radps, 2 * alpha
        self._alpha_dt, self._neg_alpha_dt = alpha * dt, -alpha * dt

    def control(self, robot: RobotObservation, dest: Destination, dt: float) -> RobotCommand:
        """The command for this frame; consumes the Destination's one-shot kick."""
        # Hot path: min/max and wrap_angle are written out (same operations, same results).
        x, y, heading = robot.x, robot.y, robot.heading
        latency = self._latency_frames
        if latency:
            for vx, vy, w in self._sent:
                x, y, heading = x + vx * dt, y + vy * dt, heading + w * dt
        derived_for = self._derived_for
        if derived_for is None or derived_for[1] != dt or derived_for[0] is not self.limits:
            self._derive(dt)
        v_max = dest.max_speed_mps
        if v_max <= 0 or self._v_max < v_max:
            v_max = self._v_max
        ex, ey = dest.x - x, dest.y - y
        dist = _hypot(ex, ey)
        if dist < _ARRIVED_M:
            want_x = want_y = 0.0
        else:
            # Speed from which we can still stop in the remaining distance (one frame early).
            left = dist - self._a_dt_dt
            speed = v_max
            stop = _sqrt(self._two_a * (0.0 if left < 0.0 else left))
            if stop < speed:
                speed = stop
            gain = _POSITION_GAIN_PER_S * dist
            if gain < speed:
                speed = gain
            want_x, want_y = ex / dist * speed, ey / dist * speed
        vx, vy = self.vx, self.vy
        dvx, dvy = want_x - vx, want_y - vy
        dv = _hypot(dvx, dvy)
        if dv > self._a_dt:
            a_max = self._a_max
            dvx, dvy = dvx / dv * a_max * dt, dvy / dv * a_max * dt
        self.vx = vx = vx + dvx
        self.vy = vy = vy + dvy

        err = _fmod(dest.rotation - heading + _PI, _TAU)  # wrap_angle(dest.rotation - heading)
        if err <= 0:
            err += _TAU
        err -= _PI
        abs_err = abs(err)
        want_w = self._w_max
        turn = _sqrt(self._two_alpha * abs_err)
        if turn < want_w:
            want_w = turn
        turn = _ANGLE_GAIN_PER_S * abs_err
        if turn < want_w:
            want_w = turn
        want_w = _copysign(want_w, err)
        w = self.w
        dw = want_w - w
        dw = dw if dw < self._alpha_dt else self._alpha_dt
        dw = dw if dw > self._neg_alpha_dt else self._neg_alpha_dt
        self.w = w = w + dw

        if latency:
            self._sent.append((vx, vy, w))
        # The robot turns its command with its true heading: convert with the best guess of it.
        c, s = _cos(heading), _sin(heading)
        cmd = self.command
        cmd.forward_mps = c * vx + s * vy
        cmd.left_mps = -s * vx + c * vy
        cmd.angular_radps = w
        cmd.dribble = dest.dribble
        cmd.kick_speed_mps = dest.kick_speed_mps
        cmd.chip = dest.chip
        dest.kick_speed_mps = 0.0
        dest.chip = False
        return cmd


class MotionLimits(ctypes.Structure):
    """native.c's MotionLimits: a controller's derived limits, for the C motion control."""

    _fields_ = [
        (name, ctypes.c_double)
        for name in (
            "dt", "v_max", "a_max", "two_a", "a_dt", "a_dt_dt", "w_max", "two_alpha", "alpha_dt", "neg_alpha_dt",
            "position_gain", "angle_gain", "arrived",
        )
    ] + [("latency", ctypes.c_int)]  # fmt: skip


class MotionBatch:
    """Motion control of every robot of a session, once a frame, in one call.

    With the compiled library (``library``: :func:`workbench.sim.native.library`), C runs
    :meth:`MotionController.control` for all robots at once (the same operations in the same
    order: bit-identical commands) and writes their drive commands to ``out`` (forward, left,
    omega per robot, in ``keys`` order; at ``out_address``), which the simulator reads directly
    (:meth:`workbench.sim.physics.Simulator.step_driven`). Each frame: :meth:`pack` each robot's
    observed pose and Destination, then :meth:`run`. Without the library, ``controllers``
    (one :class:`MotionController` a robot) do the work.
    """

    _INPUT = struct.Struct("7d")

    def __init__(
        self,
        keys: Sequence[object],
        limits: RobotConstants,
        *,
        latency_frames: int,
        dt: float,
        library: ctypes.CDLL | None,
    ) -> None:
        self.keys = list(keys)
        self.index = {key: i for i, key in enumerate(self.keys)}
        self.controllers = {key: MotionController(limits, latency_frames=latency_frames) for key in self.keys}
        self.native = library is not None and bool(self.keys)
        if not self.native:
            return
        n = len(self.keys)
        probe = MotionController(limits, latency_frames=latency_frames)
        probe._derive(dt)
        self._limits = MotionLimits(
            dt, probe._v_max, probe._a_max, probe._two_a, probe._a_dt, probe._a_dt_dt, probe._w_max,
            probe._two_alpha, probe._alpha_dt, probe._neg_alpha_dt,
            _POSITION_GAIN_PER_S, _ANGLE_GAIN_PER_S, _ARRIVED_M, latency_frames,
        )  # fmt: skip
        self.inputs = (ctypes.c_double * (7 * n))()
        self.offsets = [self._INPUT.size * i for i in range(n)]
        self.pack = self._INPUT.pack_into  # pack(inputs, offsets[i], x, y, heading, dest x, y, rotation, max speed)
        self._velocity = (ctypes.c_double * (3 * n))()
        self._sent = (ctypes.c_double * max(3 * latency_frames * n, 1))()
        self._sent_count = (ctypes.c_int * n)()
        self.out = (ctypes.c_double * (3 * n))()
        self.out_address = ctypes.addressof(self.out)
        self._control = library.motion_control
        self._args = (ctypes.addressof(self._limits), n) + tuple(
            map(ctypes.addressof, (self.inputs, self._velocity, self._sent, self._sent_count, self.out))
        )

    def run(self) -> None:
        """The C motion control of every robot from the packed inputs, into ``out``."""
        self._control(*self._args)

    def reset(self, key: object) -> None:
        """The robot was moved by hand: it starts from rest, with no commands in flight."""
        self.controllers[key].reset()
        if self.native:
            i = self.index[key]
            self._velocity[3 * i : 3 * i + 3] = [0.0, 0.0, 0.0]
            self._sent_count[i] = 0

    def set_velocity(self, key: object, vx: float, vy: float, w: float) -> None:
        """Continue from this velocity (a restored recording), as if commanded last frame."""
        controller = self.controllers[key]
        controller.vx, controller.vy, controller.w = vx, vy, w
        if self.native:
            i = self.index[key]
            self._velocity[3 * i : 3 * i + 3] = [vx, vy, w]

    def velocity(self, key: object) -> tuple[float, float, float]:
        """The robot's last commanded velocity (global frame)."""
        if self.native:
            i = self.index[key]
            return tuple(self._velocity[3 * i : 3 * i + 3])  # type: ignore[return-value]
        controller = self.controllers[key]
        return controller.vx, controller.vy, controller.w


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
    if v_max < v:  # min(v, v_max)
        v = v_max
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
    d = _hypot(dx, dy)
    if d < 1e-9:
        return 0.0
    ux, uy = dx / d, dy / d
    vx, vy = robot.vx, robot.vy
    v = vx * ux + vy * uy  # along the line
    across = abs(-vx * uy + vy * ux)
    a, v_max = limits.max_acceleration_mps2, limits.max_speed_mps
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
