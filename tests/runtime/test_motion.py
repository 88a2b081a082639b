"""Motion control (MotionBatch, C in workbench/sim/native.c), the trajectory estimates (C in
workbench/runtime/trajectory.c), and the builds of the compiled helper modules."""

from __future__ import annotations

import importlib
import math
import random
import struct
from pathlib import Path

import pytest
from helpers import REPO, import_error, without_module

from workbench import native_build
from workbench.model.system import load_system
from workbench.model.world import RobotState, Team
from workbench.plays.play import load_play
from workbench.runtime.motion import MotionBatch, rolled_position, time_to_distance, time_to_reach
from workbench.runtime.runner import Session
from workbench.sim import native
from workbench.sim.physics import Simulator
from workbench.workspace import Workspace

SYSTEM = load_system(REPO / "params" / "system.yaml")
LIMITS = SYSTEM.robot
DT = SYSTEM.loop.frame_dt_s


def bits(x: float) -> int:
    return struct.unpack("<q", struct.pack("<d", x))[0]


def test_the_c_hypot_is_pythons_hypot_bit_for_bit() -> None:
    # Motion control measures distances as the skills do (math.hypot), rounding for rounding.
    hypot = native.lib.python_hypot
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


def drive_to(
    x: float, y: float, rotation: float, *, latency_frames: int, frames: int, seen_late_frames: int | None = None
) -> list[tuple[float, ...]]:
    """One robot from rest at the origin driven by MotionBatch towards a pose, seen without
    noise but ``seen_late_frames`` late (default: the delay the controller predicts across,
    ``latency_frames``): (x, y, heading, commanded vx, vy, w) after each frame."""
    late = latency_frames if seen_late_frames is None else seen_late_frames
    sim = Simulator(SYSTEM)
    sim.set_ball(0.0, -2.5)
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    key = (Team.OURS, 0)
    motion = MotionBatch([key], LIMITS, latency_frames=latency_frames, dt=DT, out=sim.drive_commands)
    seen = [sim.robot(key)] * (late + 1)
    out = []
    for _ in range(frames):
        o = seen[0]
        motion.pack(motion.inputs, motion.offsets[0], o.x, o.y, o.heading, x, y, rotation, 0.0)
        motion.run()
        sim.step()
        r = sim.robot(key)
        seen = [*seen[1:], r]
        out.append((r.x, r.y, r.heading, *motion.velocity(key)))
    return out


@pytest.mark.parametrize("latency_frames", [0, 2])
def test_motion_control_arrives_within_the_limits_and_stops(latency_frames: int) -> None:
    log = drive_to(1.2, -0.4, 1.5, latency_frames=latency_frames, frames=240)
    assert len(log) == 240
    previous = (0.0, 0.0, 0.0)
    for *_, vx, vy, w in log:
        assert math.hypot(vx, vy) <= LIMITS.max_speed_mps + 1e-9
        assert math.hypot(vx - previous[0], vy - previous[1]) <= LIMITS.max_acceleration_mps2 * DT + 1e-9
        assert abs(w) <= LIMITS.max_angular_speed_radps + 1e-9
        assert abs(w - previous[2]) <= LIMITS.max_angular_acceleration_radps2 * DT + 1e-9
        previous = (vx, vy, w)
    x, y, heading, vx, vy, w = log[-1]
    assert math.hypot(x - 1.2, y + 0.4) < 0.005 and abs(heading - 1.5) < 0.01
    assert math.hypot(vx, vy) < 1e-3 and abs(w) < 1e-2
    assert overshoot_m(log, 1.2, -0.4) < 0.03


def overshoot_m(log: list[tuple[float, ...]], x: float, y: float) -> float:
    """How far the robot went past (x, y) along the line from the origin."""
    d = math.hypot(x, y)
    return max(((r[0] - x) * x + (r[1] - y) * y) / d for r in log)


def test_motion_control_brakes_on_where_the_robot_is_not_where_vision_saw_it() -> None:
    predicted = drive_to(1.2, -0.4, 1.5, latency_frames=3, frames=240)
    unpredicted = drive_to(1.2, -0.4, 1.5, latency_frames=0, seen_late_frames=3, frames=240)
    assert overshoot_m(predicted, 1.2, -0.4) < 0.03 < 0.1 < overshoot_m(unpredicted, 1.2, -0.4)


def test_a_destination_speed_limit_caps_the_approach() -> None:
    sim = Simulator(SYSTEM)
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    key = (Team.OURS, 0)
    motion = MotionBatch([key], LIMITS, latency_frames=0, dt=DT, out=sim.drive_commands)
    for _ in range(120):
        r = sim.robot(key)
        motion.pack(motion.inputs, motion.offsets[0], r.x, r.y, r.heading, 3.0, 0.0, 0.0, 0.8)
        motion.run()
        sim.step()
        assert math.hypot(*motion.velocity(key)[:2]) <= 0.8 + 1e-12
    assert motion.velocity(key)[0] == pytest.approx(0.8)


def session_log(restored_vx: float, frames: int) -> list[tuple[float, ...]]:
    s = Session(Workspace(REPO), load_play(REPO / "plays" / "mark.yaml"))
    s.run_to_end(max_frames=30)
    robots = s.sim.robots()
    s.reset()
    s.restore_world(
        s.sim.ball(), [RobotState(r.team, r.robot_id, r.x, r.y, r.heading, restored_vx, -0.5, 2.0) for r in robots]
    )
    key = (Team.OURS, robots[0].robot_id)
    assert s.motion.velocity(key) == (restored_vx, -0.5, 2.0)
    out = []
    for _ in range(frames):
        s.step()
        out.append(s.motion.velocity(key))
    return out


def test_a_restored_velocity_is_where_the_controller_continues_from() -> None:
    log = session_log(1.0, 3)
    # The first command is one acceleration step from the restored velocity, not from rest.
    assert math.hypot(log[0][0] - 1.0, log[0][1] + 0.5) <= LIMITS.max_acceleration_mps2 * DT + 1e-9
    assert session_log(1.0, 3) == log and session_log(0.0, 3) != log


def test_a_robot_moved_by_hand_starts_its_control_from_rest() -> None:
    s = Session(Workspace(REPO), load_play(REPO / "plays" / "mark.yaml"))
    s.run_to_end(max_frames=30)
    key = s.sim.robot_keys()[0]
    assert s.motion.velocity(key) != (0.0, 0.0, 0.0)
    s.move_robot(key, 0.5, -0.5, 1.0)
    assert s.motion.velocity(key) == (0.0, 0.0, 0.0)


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


def test_time_to_distance_arriving_at_rest_is_the_bang_bang_profile() -> None:
    a, v_max = 2.0, 3.0
    # Too short to reach the top speed: accelerate half way, brake the other half.
    assert time_to_distance(1.0, 0.0, v_max, a, final_speed_mps=0.0) == pytest.approx(2 * math.sqrt(1.0 / a))
    # Long enough to cruise: up to the top speed, cruise, brake.
    assert time_to_distance(10.0, 0.0, v_max, a, final_speed_mps=0.0) == pytest.approx(10.0 / v_max + v_max / a)
    # Arriving slower never takes less time than flying through.
    for d in (0.1, 1.0, 5.0):
        for v in (-1.0, 0.0, 1.5, 3.0):
            assert time_to_distance(d, v, v_max, a, final_speed_mps=0.0) >= time_to_distance(d, v, v_max, a)


def test_time_to_distance_too_fast_to_stop_overshoots_and_comes_back_without_a_jump() -> None:
    a, v_max, v = 2.0, 3.0, 2.0
    hard = 1.25 * a  # the braking reserve: up to this the robot is taken to brake in time
    boundary = v * v / (2 * hard)
    just_in, just_over = (
        time_to_distance(d, v, v_max, a, final_speed_mps=0.0) for d in (boundary, boundary * (1 - 1e-6))
    )
    assert just_in == pytest.approx(2 * boundary / v)
    assert just_over == pytest.approx(just_in, rel=1e-2)
    # Much too close: stop (v / hard), then come back the overshoot from rest.
    over = boundary - 0.01
    expected = v / hard + time_to_distance(over, 0.0, v_max, a, final_speed_mps=0.0)
    assert time_to_distance(0.01, v, v_max, a, final_speed_mps=0.0) == pytest.approx(expected)


def test_the_trajectory_estimates_raise_what_python_arithmetic_would() -> None:
    robot = RobotState(Team.OURS, 0, 0.0, 0.0, 0.0, 0.5, 0.0)
    with pytest.raises(ZeroDivisionError):
        time_to_distance(1.0, 0.5, 2.0, 0.0)
    with pytest.raises(ValueError, match="math domain error"):
        time_to_distance(-5.0, 0.0, 2.0, 1.0)  # a negative distance (documented: >= 0)
    with pytest.raises(TypeError, match="unexpected keyword argument 'final'"):
        time_to_reach(robot, 1.0, 1.0, LIMITS, final=1.0)  # type: ignore[call-arg]
    with pytest.raises(TypeError):
        time_to_reach(robot, "1.0", 1.0, LIMITS)  # type: ignore[arg-type]
    with pytest.raises(AttributeError, match="'x'"):
        time_to_reach(object(), 1.0, 1.0, LIMITS)  # type: ignore[arg-type]
    with pytest.raises(AttributeError, match="max_acceleration_mps2"):
        time_to_reach(robot, 1.0, 1.0, object())  # type: ignore[arg-type]


def test_the_trajectory_estimates_document_their_signatures() -> None:
    import inspect

    assert str(inspect.signature(time_to_reach)) == "(robot, x, y, limits, /, *, final_speed_mps=None)"
    assert "rolling" in (rolled_position.__doc__ or "")


# The two compiled modules of skills' helpers: (name, its sources' name in native_build, a module importing it).
HELPER_MODULES = [
    ("workbench.runtime._trajectory", "TRAJECTORY_SOURCES", "workbench.runtime.motion"),
    ("workbench.model._geometry", "GEOMETRY_SOURCES", "workbench.model.geometry"),
]


@pytest.mark.parametrize(("name", "sources", "importer"), HELPER_MODULES)
def test_a_compiled_helper_module_is_the_build_of_the_sources_beside_it(name: str, sources: str, importer: str) -> None:
    module = importlib.import_module(name)
    assert module.source_hash == native_build.source_hash(getattr(native_build, sources))


@pytest.mark.parametrize(("name", "sources", "importer"), HELPER_MODULES)
def test_a_helper_module_built_from_other_sources_is_refused_with_how_to_rebuild(
    name: str, sources: str, importer: str
) -> None:
    last = import_error(
        "from workbench import native_build\n"
        "real = native_build.source_hash\n"
        "native_build.source_hash = lambda sources=native_build.SOURCES: "
        f"'edited' if sources == native_build.{sources} else real(sources)",
        importer,
    )
    assert last.startswith(f"ImportError: {name} was not built from workbench/")
    assert "uv pip install -e ." in last


@pytest.mark.parametrize(("name", "sources", "importer"), HELPER_MODULES)
def test_without_a_helper_module_the_import_says_how_to_build_it_in_one_line(
    name: str, sources: str, importer: str
) -> None:
    last = import_error(without_module(name), importer)
    assert last.startswith(f"ImportError: {name}") and "uv pip install -e ." in last


@pytest.mark.parametrize(("name", "sources", "importer"), HELPER_MODULES)
def test_a_helper_modules_type_stub_declares_its_functions_as_built(name: str, sources: str, importer: str) -> None:
    # The .pyi beside the compiled module is what editors and type checkers read: the same
    # functions, with the same parameters (names, kinds, defaults), as the module built.
    import ast
    import inspect

    module = importlib.import_module(name)
    stub = Path(module.__file__).with_name(name.rsplit(".", 1)[1] + ".pyi")
    declared = {f.name: f for f in ast.parse(stub.read_text()).body if isinstance(f, ast.FunctionDef)}
    built = {n: f for n, f in vars(module).items() if callable(f) and not n.startswith("_")}
    assert sorted(declared) == sorted(built)
    for fname, func in built.items():
        a = declared[fname].args
        kinds = [(p.arg, "POSITIONAL_ONLY") for p in a.posonlyargs] + [(p.arg, "KEYWORD_ONLY") for p in a.kwonlyargs]
        params = inspect.signature(func).parameters.values()
        assert [(p.name, p.kind.name) for p in params] == kinds, fname
        defaults = [ast.literal_eval(d) for d in a.kw_defaults]
        assert [p.default for p in params if p.kind is p.KEYWORD_ONLY] == defaults, fname
