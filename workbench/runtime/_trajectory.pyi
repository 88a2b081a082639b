# Types of the compiled trajectory estimates (workbench/runtime/trajectory.c documents them;
# tests/runtime/test_motion.py checks these signatures against the built module's).
from typing import Protocol

class _Moving(Protocol):
    x: float
    y: float
    vx: float
    vy: float

class _Limits(Protocol):
    max_speed_mps: float
    max_acceleration_mps2: float

source_hash: str

def time_to_distance(
    distance_m: float,
    speed_mps: float,
    max_speed_mps: float,
    max_accel_mps2: float,
    /,
    *,
    final_speed_mps: float | None = None,
) -> float: ...
def time_to_reach(
    robot: _Moving, x: float, y: float, limits: _Limits, /, *, final_speed_mps: float | None = None
) -> float: ...
def rolled_position(
    x: float, y: float, vx: float, vy: float, t_s: float, decel_mps2: float, /
) -> tuple[float, float]: ...
