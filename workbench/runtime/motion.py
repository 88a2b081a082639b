"""Motion control and trajectory estimates.

Motion control (:class:`MotionBatch`) turns every robot's :class:`Destination` into its drive
command each frame: a time-optimal (bang-bang) approach to the target pose, clipped to the
robot's speed and acceleration limits, in the robot's own frame.

The trajectory estimates answer the questions skills ask most (the seed's intercept does): how
long until this robot can be there (:func:`time_to_reach`, :func:`time_to_distance`), and where
will the rolling ball be (:func:`rolled_position`)? Skills call them in searches, dozens of
times a robot a frame, so they are compiled: ``trajectory.c`` beside this module, built at
install (``workbench.runtime._trajectory``), is their one implementation and says how they
work; ``help()`` on each gives its documentation. Importing this module fails, with one line
saying how to build it, where that compiled module is missing or stale.
"""

from __future__ import annotations

import struct
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from workbench import native_build
from workbench.model.system import RobotConstants
from workbench.sim.native import ffi, lib

if TYPE_CHECKING:  # their types: _trajectory.pyi
    from workbench.runtime._trajectory import rolled_position, time_to_distance, time_to_reach
else:
    _trajectory = native_build.load_extension("workbench.runtime._trajectory", native_build.TRAJECTORY_SOURCES)
    rolled_position = _trajectory.rolled_position
    time_to_distance = _trajectory.time_to_distance
    time_to_reach = _trajectory.time_to_reach

__all__ = ["MotionBatch", "rolled_position", "time_to_distance", "time_to_reach"]

# Proportional gains close to the target, where sqrt(2 a d) would overshoot in one frame.
_POSITION_GAIN_PER_S = 6.0
_ANGLE_GAIN_PER_S = 8.0
_ARRIVED_M = 0.002  # closer than this, the robot is there: no translation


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
