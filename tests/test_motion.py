"""Motion control in C (MotionBatch) against the Python controllers: the same numbers, bit for bit."""

from __future__ import annotations

import math
import random
import struct

import pytest
from helpers import REPO

from workbench.model.system import load_system
from workbench.model.world import RobotState, Team
from workbench.plays.play import load_play
from workbench.runtime.motion import time_to_distance, time_to_reach
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset
from workbench.sim import native
from workbench.workspace import Workspace

needs_compiler = pytest.mark.skipif(
    native.library() is None, reason="no compiled code (no C compiler, or WORKBENCH_PURE_PYTHON): Python motion only"
)

# Plays where robots of both teams kick, chip, dribble, push each other and get pushed.
PLAYS = ["simple_kick", "dribble_point", "chip_kick", "strip_ball", "turn_and_kick_pressure", "shot_block_rolling"]


def bits(x: float) -> int:
    return struct.unpack("<q", struct.pack("<d", x))[0]


@needs_compiler
def test_the_c_hypot_is_pythons_hypot_bit_for_bit() -> None:
    hypot = native.library().python_hypot
    rng = random.Random(3)
    special = [0.0, -0.0, 5e-324, 2.2250738585072014e-308, 1e-300, 1.0, 3.0, 4.0, 1e300, 1.7976931348623157e308]
    pairs = [(a, b) for a in special for b in special]
    pairs += [(math.inf, 1.0), (1.0, -math.inf), (math.nan, 2.0), (math.inf, math.nan)]
    for _ in range(200_000):
        scale = 10.0 ** rng.uniform(-8, 4)
        x = rng.gauss(0, scale)
        y = rng.gauss(0, scale) * rng.choice([1.0, 1e-3, 1e-9])
        pairs.append((x, y))
    wrong = [(x, y) for x, y in pairs if bits(hypot(x, y)) != bits(math.hypot(x, y))]
    assert not [p for p in wrong if not all(math.isnan(v) for v in (hypot(*p), math.hypot(*p)))]


def world_log(play_name: str, vision: VisionPreset, *, batch: bool, frames: int = 400) -> list[tuple[float, ...]]:
    session = Session(Workspace(REPO), load_play(REPO / "plays" / f"{play_name}.yaml"), seed=2, vision=vision)
    if not batch:
        session.motion.native = False  # the per-robot Python controllers and Simulator.step
    out: list[tuple[float, ...]] = []
    for frame in range(frames):
        if frame == 150:  # moved by hand mid-play: the controller starts from rest
            key = session.sim.robot_keys()[0]
            session.move_robot(key, 0.5, -0.5, 1.0)
        session.step()
        b = session.sim.ball()
        out.append((b.x, b.y, b.z, b.vx, b.vy, b.vz))
        out.extend((r.x, r.y, r.heading, r.vx, r.vy, r.omega) for r in session.sim.robots())
        if session.outcome is not None:
            break
    return out


@needs_compiler
@pytest.mark.parametrize("vision", [VisionPreset.PERFECT, VisionPreset.REALISTIC])
@pytest.mark.parametrize("play_name", PLAYS)
def test_batched_c_motion_control_drives_as_the_python_controllers(play_name: str, vision: VisionPreset) -> None:
    batched = world_log(play_name, vision, batch=True)
    assert len(batched) > 50
    assert batched == world_log(play_name, vision, batch=False)


@needs_compiler
def test_a_restored_velocity_is_where_the_c_controller_continues_from() -> None:
    sessions = []
    for batch in (True, False):
        s = Session(Workspace(REPO), load_play(REPO / "plays" / "mark.yaml"))
        if not batch:
            s.motion.native = False
        s.run_to_end(max_frames=30)
        robots = s.sim.robots()
        s.reset()
        s.restore_world(
            s.sim.ball(), [RobotState(r.team, r.robot_id, r.x, r.y, r.heading, 1.0, -0.5, 2.0) for r in robots]
        )
        key = (Team.OURS, robots[0].robot_id)
        assert s.motion.velocity(key) == (1.0, -0.5, 2.0)
        s.run_to_end(max_frames=60)
        sessions.append([(r.x, r.y, r.heading, r.vx, r.vy, r.omega) for r in s.sim.robots()])
    assert sessions[0] == sessions[1]


def test_time_to_reach_is_time_to_distance_along_the_line_or_the_braking_across_it() -> None:
    limits = load_system(REPO / "params" / "system.yaml").robot
    rng = random.Random(5)
    for _ in range(5000):
        robot = RobotState(Team.OURS, 0, rng.uniform(-4, 4), rng.uniform(-3, 3), 0.0, rng.gauss(0, 2), rng.gauss(0, 2))
        x, y = rng.uniform(-4, 4), rng.uniform(-3, 3)
        d = math.hypot(x - robot.x, y - robot.y)
        ux, uy = (x - robot.x) / d, (y - robot.y) / d
        along = time_to_distance(d, robot.vx * ux + robot.vy * uy, limits.max_speed_mps, limits.max_acceleration_mps2)
        braking = abs(-robot.vx * uy + robot.vy * ux) / limits.max_acceleration_mps2
        assert time_to_reach(robot, x, y, limits) == max(along, braking)
    assert time_to_reach(robot, robot.x, robot.y, limits) == 0.0
