"""Benchmark the simulator: frames a second and real-time factor.

Run: ``python bench/bench_physics.py``. Each scene is stepped for a stretch of simulated
time with every robot commanded every frame by a simple go-to-point controller (3 m/s,
3 m/s^2) chasing targets that wander over the field, so robots meet each other and the ball
the way they do in trials. Reported: frames/s of the whole loop (reading states, making
commands, stepping) and of ``Simulator.step`` alone, and the real-time factor of the loop.
A last scene pushes six robots against a wall, the worst case for the speculative contacts.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from pathlib import Path

from workbench.model.system import SystemParams, load_system
from workbench.model.world import RobotCommand, RobotKey, Team
from workbench.sim.physics import Simulator

SYSTEM_FILE = Path(__file__).resolve().parents[1] / "params" / "system.yaml"


def _target(index: int, time_s: float, system: SystemParams) -> tuple[float, float]:
    """A point wandering over the field on a Lissajous path (one per robot)."""
    f = system.field
    return (
        0.9 * f.half_length_m * math.sin(0.31 * time_s * (1 + 0.13 * index) + index),
        0.9 * f.half_width_m * math.sin(0.23 * time_s * (1 + 0.07 * index) + 2.1 * index),
    )


def _go_to(
    sim: Simulator,
    keys: list[RobotKey],
    previous: dict[RobotKey, tuple[float, float]],
    time_s: float,
    system: SystemParams,
) -> dict[RobotKey, RobotCommand]:
    """Robot-frame commands toward each robot's target, speed and acceleration limited."""
    rc = system.robot
    dv_max = rc.max_acceleration_mps2 * system.loop.frame_dt_s
    ball = sim.ball()
    commands = {}
    for index, state in enumerate(sim.robots()):
        key = (state.team, state.robot_id)
        if key not in keys:
            continue
        tx, ty = _target(index, time_s, system)
        dx, dy = tx - state.x, ty - state.y
        dist = math.hypot(dx, dy)
        speed = min(rc.max_speed_mps, math.sqrt(2 * rc.max_acceleration_mps2 * dist))
        gx, gy = (dx / dist * speed, dy / dist * speed) if dist > 1e-6 else (0.0, 0.0)
        px, py = previous.get(key, (0.0, 0.0))
        ex, ey = gx - px, gy - py
        step = math.hypot(ex, ey)
        if step > dv_max:
            gx, gy = px + ex / step * dv_max, py + ey / step * dv_max
        previous[key] = (gx, gy)
        c, s = math.cos(state.heading), math.sin(state.heading)
        face = math.atan2(ball.y - state.y, ball.x - state.x)
        turn = math.remainder(face - state.heading, 2 * math.pi)
        commands[key] = RobotCommand(
            forward_mps=c * gx + s * gy,
            left_mps=-s * gx + c * gy,
            angular_radps=max(-4.0, min(4.0, 4.0 * turn)),
            dribble=True,
            kick_speed_mps=3.0,
        )
    return commands


def _scene_1v1(sim: Simulator) -> list[RobotKey]:
    sim.add_robot(Team.OURS, 0, -1.0, 0.0, 0.0)
    sim.add_robot(Team.THEIRS, 0, 1.0, 0.3, math.pi)  # an idle opponent: no commands
    sim.set_ball(-0.5, 0.0)
    return [(Team.OURS, 0)]


def _scene_12(sim: Simulator) -> list[RobotKey]:
    keys: list[RobotKey] = []
    for i in range(6):
        sim.add_robot(Team.OURS, i, -3.5 + 0.6 * i, -1.0 + 0.4 * i, 0.0)
        sim.add_robot(Team.THEIRS, i, 3.5 - 0.6 * i, 1.0 - 0.4 * i, math.pi)
        keys += [(Team.OURS, i), (Team.THEIRS, i)]
    sim.set_ball(0.0, 0.0, vx=1.0, vy=0.5)
    return keys


def _loop(build: Callable[[Simulator], list[RobotKey]], frames: int) -> tuple[float, float, float]:
    """One run: (loop seconds, seconds inside step, simulated seconds)."""
    system = load_system(SYSTEM_FILE)
    sim = Simulator(system)
    keys = build(sim)
    previous: dict[RobotKey, tuple[float, float]] = {}
    in_step_s = 0.0
    start = time.perf_counter()
    for _ in range(frames):
        commands = _go_to(sim, keys, previous, sim.time_s, system)
        t0 = time.perf_counter()
        sim.step(sim.set_commands(commands))
        in_step_s += time.perf_counter() - t0
    return time.perf_counter() - start, in_step_s, frames * system.loop.frame_dt_s


def run(name: str, build: Callable[[Simulator], list[RobotKey]], frames: int, repeats: int = 3) -> None:
    """Best of ``repeats`` runs (other processes on the machine only ever slow a run down)."""
    runs = [_loop(build, frames) for _ in range(repeats)]
    loop_s = min(r[0] for r in runs)
    step_s = min(r[1] for r in runs)
    simulated = runs[0][2]
    print(
        f"{name:30s} loop {frames / loop_s:7.0f} frames/s (x{simulated / loop_s:5.1f} real time)"
        f"   step alone {frames / step_s:7.0f} frames/s (x{simulated / step_s:5.1f})"
    )


def run_wall_push(frames: int, repeats: int = 3) -> None:
    best_s = math.inf
    for _ in range(repeats):
        system = load_system(SYSTEM_FILE)
        sim = Simulator(system)
        sim.set_ball(0.0, 0.0)
        x = system.field.wall_x_m - 0.5
        commands = {}
        for i in range(6):
            sim.add_robot(Team.OURS, i, x, -2.0 + 0.8 * i, 0.0)
            commands[(Team.OURS, i)] = RobotCommand(forward_mps=3.0, left_mps=0.3)
        start = time.perf_counter()
        for _ in range(frames):
            sim.step(sim.set_commands(commands))
        best_s = min(best_s, time.perf_counter() - start)
    simulated = frames * system.loop.frame_dt_s
    print(f"{'6 robots pushing a wall':30s} step alone {frames / best_s:7.0f} frames/s (x{simulated / best_s:5.1f})")


def main() -> None:
    system = load_system(SYSTEM_FILE)
    print(
        f"{system.loop.vision_rate_hz:.0f} frames/s x {system.loop.physics_substeps} substeps (more for a fast ball), "
        f"division {system.division}"
    )
    run("1 robot + 1 opponent + ball", _scene_1v1, 6000)
    run("12 robots + ball", _scene_12, 3000)
    run_wall_push(1000)


if __name__ == "__main__":
    main()
