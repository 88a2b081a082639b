"""Tests of the 2D simulator against the physics it promises (real pymunk, no sleeps)."""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from pathlib import Path

import pymunk
import pytest
from helpers import import_error, without_module

from workbench import native_build
from workbench.model.system import SystemParams, load_system
from workbench.model.world import RobotCommand, RobotKey, RobotState, Team
from workbench.sim import native
from workbench.sim.physics import Simulator, _robot_vertices

SYSTEM = load_system(Path(__file__).parents[2] / "params" / "system.yaml")
RC = SYSTEM.robot
BC = SYSTEM.ball
FIELD = SYSTEM.field
FRAME_S = SYSTEM.loop.frame_dt_s
US: RobotKey = (Team.OURS, 0)
THEM: RobotKey = (Team.THEIRS, 0)
MOUTH_M = RC.front_distance_m + BC.radius_m  # centre to a ball resting at the mouth
VERTICES = _robot_vertices(RC.radius_m, RC.front_distance_m)
OVERLAP_LIMIT_M = 1e-3


def make_sim(system: SystemParams = SYSTEM) -> Simulator:
    sim = Simulator(system)
    sim.set_ball(0.0, -2.5)  # out of the way unless a test places it
    return sim


def ball_speed(sim: Simulator) -> float:
    b = sim.ball()
    return math.hypot(b.vx, b.vy)


def step(sim: Simulator, commands: Mapping[RobotKey, RobotCommand]) -> None:
    """One frame with these commands (a zero command for every other robot)."""
    sim.step(sim.set_commands(commands))


def run_frames(sim: Simulator, frames: int, commands: dict | None = None) -> Iterator[int]:
    """Step ``frames`` times with fixed commands, yielding after each frame."""
    for i in range(frames):
        step(sim, commands or {})
        yield i


def _robot_shape(state: RobotState, grown_m: float = 0.0) -> pymunk.Poly:
    body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
    body.position = (state.x, state.y)
    body.angle = state.heading
    shape = pymunk.Poly(body, VERTICES, radius=grown_m)
    shape.cache_bb()  # a shape outside a space must be told where its body is
    return shape


def _depth_m(a: pymunk.Shape, b: pymunk.Shape) -> float:
    """Penetration depth of two shapes (0 when apart), measured by pymunk itself."""
    try:
        points = a.shapes_collide(b).points
    except AssertionError:  # pymunk 7 asserts on an empty contact set: no contact
        return 0.0
    return max(0.0, *(-p.distance for p in points))


def robot_overlap_m(a: RobotState, b: RobotState, grown_m: float = 0.0) -> float:
    """How deep two robot outlines overlap (the first grown by ``grown_m``)."""
    return _depth_m(_robot_shape(a, grown_m), _robot_shape(b))


def _wall_boxes() -> list[pymunk.Poly]:
    """The field walls and both goals, built from the field geometry (not the simulator)."""
    static = pymunk.Body(body_type=pymunk.Body.STATIC)
    wx, wy, t = FIELD.wall_x_m, FIELD.wall_y_m, 1.0
    hl, hw, back, g = FIELD.half_length_m, FIELD.goal_width_m / 2, FIELD.goal_depth_m, 0.02
    boxes = [
        (wx, -wy - t, wx + t, wy + t),
        (-wx - t, -wy - t, -wx, wy + t),
        (-wx, wy, wx, wy + t),
        (-wx, -wy - t, wx, -wy),
    ]
    for x0, x1 in ((hl, hl + back + g), (-hl - back - g, -hl)):
        boxes += [(x0, hw, x1, hw + g), (x0, -hw - g, x1, -hw)]
    boxes += [(hl + back, -hw - g, hl + back + g, hw + g), (-hl - back - g, -hw - g, -hl - back, hw + g)]
    shapes = [pymunk.Poly(static, [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]) for x0, y0, x1, y1 in boxes]
    for shape in shapes:
        shape.cache_bb()
    return shapes


WALL_BOXES = _wall_boxes()


def wall_overlap_m(state: RobotState, grown_m: float = 0.0) -> float:
    """How deep a robot outline (grown by ``grown_m``) reaches into any wall or goal wall."""
    shape = _robot_shape(state, grown_m)
    return max(_depth_m(shape, box) for box in WALL_BOXES)


def place_ball_in_mouth(sim: Simulator, key: RobotKey) -> None:
    r = sim.robot(key)
    reach = MOUTH_M + 0.001
    sim.set_ball(r.x + reach * math.cos(r.heading), r.y + reach * math.sin(r.heading))


def mouth_distance_m(sim: Simulator, key: RobotKey) -> float:
    """Distance of the ball from the robot's mouth point (where the dribbler holds it)."""
    r, b = sim.robot(key), sim.ball()
    return math.hypot(b.x - r.x - MOUTH_M * math.cos(r.heading), b.y - r.y - MOUTH_M * math.sin(r.heading))


# ------------------------------------------------------------------------------ ball friction


def test_rolling_ball_stops_at_the_analytic_distance_and_stays() -> None:
    sim = make_sim()
    speed = 1.5
    sim.set_ball(-2.0, 1.5, vx=speed)
    for _ in run_frames(sim, 600):
        if ball_speed(sim) == 0.0:
            break
    travelled = sim.ball().x + 2.0
    expected = speed**2 / (2 * BC.rolling_deceleration_mps2)
    assert travelled == pytest.approx(expected, rel=0.03)
    rest = sim.ball()
    for _ in run_frames(sim, 30):
        assert sim.ball() == rest  # clamped at zero: no creep, no jitter


def test_flat_kick_slides_then_rolls() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -3.5, 1.5, 0.0)
    place_ball_in_mouth(sim, US)
    kick_mps = 2.0
    step(sim, {US: RobotCommand(kick_speed_mps=kick_mps)})
    start_x = sim.ball().x - kick_mps * FRAME_S  # about where it was when kicked
    speeds = [ball_speed(sim)]
    for _ in run_frames(sim, 900):
        speeds.append(ball_speed(sim))
        if speeds[-1] == 0.0:
            break
    early = (speeds[0] - speeds[6]) / (6 * FRAME_S)
    late = (speeds[60] - speeds[120]) / (60 * FRAME_S)
    assert early == pytest.approx(BC.sliding_deceleration_mps2, rel=0.05)
    assert late == pytest.approx(BC.rolling_deceleration_mps2, rel=0.05)
    roll_mps = kick_mps * 5 / 7
    expected = (kick_mps**2 - roll_mps**2) / (2 * BC.sliding_deceleration_mps2) + roll_mps**2 / (
        2 * BC.rolling_deceleration_mps2
    )
    assert sim.ball().x - start_x == pytest.approx(expected, rel=0.03)


# ------------------------------------------------------------------------------ kicker


def test_kick_is_capped_at_max_kick_speed() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -3.0, 0.0, 0.0)
    place_ball_in_mouth(sim, US)
    step(sim, {US: RobotCommand(kick_speed_mps=12.0)})
    assert sim.last_kick == (US, RC.max_kick_speed_mps, False)
    assert RC.max_kick_speed_mps * 0.98 < ball_speed(sim) <= RC.max_kick_speed_mps
    assert sim.ball().vx > 0


@pytest.mark.parametrize(
    ("ahead_m", "lateral_m"),
    [(0.3, 0.0), (MOUTH_M, RC.mouth_half_width_m + 0.02), (-MOUTH_M - 0.05, 0.0)],
    ids=["too-far", "beside-the-mouth", "behind"],
)
def test_no_kick_without_the_ball_in_the_mouth(ahead_m: float, lateral_m: float) -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, math.pi / 2)
    sim.set_ball(-lateral_m, ahead_m)  # robot faces +y
    assert not sim.ball_in_mouth(US)
    before = sim.ball()
    for _ in run_frames(sim, 5, {US: RobotCommand(kick_speed_mps=5.0)}):
        pass
    assert sim.last_kick is None
    assert sim.ball() == before


def test_chip_flies_over_a_robot_then_lands_and_rolls() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -3.5, 1.0, 0.0)
    sim.add_robot(Team.THEIRS, 0, -2.5, 1.0, math.pi)
    place_ball_in_mouth(sim, US)
    step(sim, {US: RobotCommand(kick_speed_mps=6.5, chip=True)})
    assert sim.last_kick == (US, 6.5, True)
    height_passing = None
    landed_frame = None
    for i in run_frames(sim, 300):
        b = sim.ball()
        if height_passing is None and b.x > -2.5:
            height_passing = b.z
        if landed_frame is None and i > 5 and b.z == 0.0 and b.vz == 0.0:
            landed_frame = i
            break
    assert height_passing is not None and height_passing > RC.height_m
    assert landed_frame is not None
    assert sim.robot(THEM).x == pytest.approx(-2.5, abs=1e-4)  # never touched
    speed_at_landing = ball_speed(sim)
    for _ in run_frames(sim, 20):
        assert sim.ball().z == 0.0
    assert 0.0 < ball_speed(sim) < speed_at_landing  # on the carpet, slowing down


# ------------------------------------------------------------------------------ contacts


def test_robot_follows_its_robot_frame_command() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, math.pi / 2)
    for _ in run_frames(sim, 60, {US: RobotCommand(forward_mps=1.0, left_mps=0.5)}):
        pass
    r = sim.robot(US)
    assert r.vx == pytest.approx(-0.5, abs=1e-3)  # left of a robot facing +y is -x
    assert r.vy == pytest.approx(1.0, abs=1e-3)
    for _ in run_frames(sim, 30):  # no command: a zero command
        pass
    assert math.hypot(sim.robot(US).vx, sim.robot(US).vy) < 1e-6


def towards(state: RobotState, vx: float, vy: float, turn: float = 0.0) -> RobotCommand:
    """The robot-frame command that moves a robot at a global velocity (as motion control does)."""
    c, s = math.cos(state.heading), math.sin(state.heading)
    return RobotCommand(forward_mps=c * vx + s * vy, left_mps=-s * vx + c * vy, angular_radps=turn)


WALL_RUNS = {
    # name: (x, y, heading, global vx, global vy, turn rate)
    "field-wall-3mps": (3.8, 1.5, 0.0, 3.0, 0.0, 0.0),
    "field-wall-8mps-commanded": (3.8, 1.5, 0.0, 8.0, 0.0, 0.0),
    "goal-back-wall": (3.8, 0.0, 0.0, 3.0, 0.0, 0.0),
    "touch-wall-sideways": (0.0, 2.6, 0.0, 0.0, 3.0, 0.0),
    "corner-spinning": (3.9, 2.4, 0.7, 2.1, 2.1, 8.0),
    "goal-post-oblique-turning": (4.0, 0.9, -0.6, 2.4, -1.8, -2.0),
    "goal-post-tip": (4.0, 0.56, 0.0, 3.0, 0.0, 0.0),
    "own-goal-backwards": (-3.9, 0.1, 0.0, -3.0, 0.0, 0.0),
}


@pytest.mark.parametrize("run", WALL_RUNS.values(), ids=WALL_RUNS.keys())
def test_robot_driven_into_a_wall_never_passes_it(run: tuple[float, ...]) -> None:
    x, y, heading, vx, vy, turn = run
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, x, y, heading)
    worst = 0.0
    for _ in range(120):
        step(sim, {US: towards(sim.robot(US), vx, vy, turn)})
        r = sim.robot(US)
        worst = max(worst, wall_overlap_m(r))
        assert abs(r.x) < FIELD.wall_x_m and abs(r.y) < FIELD.wall_y_m
    assert worst < OVERLAP_LIMIT_M
    assert math.hypot(r.x - x, r.y - y) > 0.3  # it did get to the wall
    if turn == 0.0:  # and pushes against it, touching (no gap either)
        assert wall_overlap_m(r, grown_m=OVERLAP_LIMIT_M) > 0.0


PUSHES = {
    # name: (their x, their y, their heading, our turn rate)
    "head-on": (0.5, 0.0, math.pi, 0.0),
    "offset": (0.5, 0.06, math.pi, 0.0),
    "front-into-back": (0.5, 0.0, 0.0, 0.0),
    "spinning": (0.5, 0.02, math.pi, 8.0),
    "glancing": (0.5, 0.12, 2.5, 0.0),
}


@pytest.mark.parametrize("push", PUSHES.values(), ids=PUSHES.keys())
def test_robots_driven_into_each_other_never_overlap(push: tuple[float, ...]) -> None:
    their_x, their_y, their_heading, turn = push
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -0.5, 0.0, 0.0)
    sim.add_robot(Team.THEIRS, 0, their_x, their_y, their_heading)
    worst = 0.0
    for _ in range(120):  # both at full speed at each other for 2 s
        step(sim, {US: towards(sim.robot(US), 3.0, 0.0, turn), THEM: towards(sim.robot(THEM), -3.0, 0.0)})
        worst = max(worst, robot_overlap_m(sim.robot(US), sim.robot(THEM)))
    assert worst < OVERLAP_LIMIT_M
    assert sim.robot(US).x > -0.4  # they did meet
    if push == PUSHES["head-on"]:  # and push on each other, touching
        assert robot_overlap_m(sim.robot(US), sim.robot(THEM), grown_m=OVERLAP_LIMIT_M) > 0.0


BALLS_AT_WALLS = {
    # name: (x, y, direction); a 6.5 m/s kick, and a 9.5 m/s ball (a kick from a robot at 3 m/s)
    "field-wall": (3.5, 1.5, 0.0),
    "into-goal": (3.5, 0.0, 0.0),
    "goal-post": (3.6, 0.3, 0.25),
    "touch-wall": (0.0, 2.0, math.pi / 2),
    "corner": (3.5, 2.0, math.pi / 4),
    "own-goal-across": (-4.0, -0.3, 2.6),
    "inside-goal-across": (FIELD.half_length_m + 0.1, -0.2, math.pi / 2),
}


@pytest.mark.parametrize("shot", BALLS_AT_WALLS.values(), ids=BALLS_AT_WALLS.keys())
@pytest.mark.parametrize("speed_mps", [6.5, 9.5])
def test_fast_ball_into_a_wall_stays_in(shot: tuple[float, float, float], speed_mps: float) -> None:
    x, y, direction = shot
    sim = make_sim()
    if speed_mps <= RC.max_kick_speed_mps and abs(x) < FIELD.half_length_m:
        sim.add_robot(Team.OURS, 0, x, y, direction)
        place_ball_in_mouth(sim, US)
        step(sim, {US: RobotCommand(kick_speed_mps=speed_mps)})
        assert sim.last_kick is not None
    else:
        sim.set_ball(x, y, vx=speed_mps * math.cos(direction), vy=speed_mps * math.sin(direction))
    back_x = FIELD.half_length_m + FIELD.goal_depth_m
    was_in_goal = False
    for _ in run_frames(sim, 180):
        b = sim.ball()
        assert abs(b.x) < FIELD.wall_x_m and abs(b.y) < FIELD.wall_y_m
        if sim.goal_scored() is not None:
            was_in_goal = True
            assert abs(b.x) <= back_x
        elif was_in_goal:  # a ball in the goal stays in it (or rolls out the front)
            assert abs(b.x) < FIELD.half_length_m + BC.radius_m


@pytest.mark.parametrize("speed_mps", [0.0, 2.0, 4.0, 6.5, 9.5])
def test_a_fast_ball_gets_more_substeps_and_moves_at_most_the_travel_in_one(speed_mps: float) -> None:
    sim = make_sim()
    sim.set_ball(0.0, 0.0, vx=speed_mps)
    loop = SYSTEM.loop
    steps: list[float] = []
    sim._ball_body.velocity_func = lambda body, gravity, damping, dt: steps.append(dt)
    step(sim, {})
    needed = math.ceil(speed_mps * loop.frame_dt_s / loop.max_ball_travel_m)
    assert len(steps) == sim.substeps_last_frame == max(loop.physics_substeps, needed)
    assert sum(steps) == pytest.approx(loop.frame_dt_s)
    assert speed_mps * steps[0] <= loop.max_ball_travel_m + 1e-12
    assert sim.ball().x == pytest.approx(speed_mps * loop.frame_dt_s, rel=1e-3, abs=1e-9)


# ------------------------------------------------------------------------------ determinism


def scripted_trial() -> list[tuple[float, ...]]:
    """A trial with driving, dribbling, a kick, a chip and robot contacts; all floats out."""
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -1.0, 0.0, 0.0)
    sim.add_robot(Team.THEIRS, 0, 1.0, 0.05, math.pi)
    sim.add_robot(Team.THEIRS, 1, 0.0, 1.0, -math.pi / 2)
    sim.set_ball(-0.85, 0.0)
    out: list[tuple[float, ...]] = []
    for frame in range(240):
        phase = frame * 0.05
        commands = {
            US: RobotCommand(
                forward_mps=1.5 + math.sin(phase),
                angular_radps=math.cos(phase),
                dribble=frame < 100,
                kick_speed_mps=4.0 if frame in (100, 180) else 0.0,
                chip=frame == 180,
            ),
            THEM: RobotCommand(forward_mps=2.0, angular_radps=0.5 * math.sin(phase)),
        }
        if frame % 50 == 0:
            commands[(Team.THEIRS, 1)] = RobotCommand(forward_mps=2.5)
        step(sim, commands)
        b = sim.ball()
        out.append((sim.time_s, b.x, b.y, b.z, b.vx, b.vy, b.vz))
        out.extend((r.x, r.y, r.heading, r.vx, r.vy, r.omega) for r in sim.robots())
    return out


def test_identical_calls_give_identical_floats() -> None:
    assert scripted_trial() == scripted_trial()


def crowd_trial() -> list[tuple[float, ...]]:
    """Six robots crowding one point near a corner, spinning: robot-robot and wall contacts."""
    sim = make_sim()
    keys = [(Team.OURS if i % 2 else Team.THEIRS, i) for i in range(6)]
    for i, key in enumerate(keys):
        sim.add_robot(*key, 2.0 + 0.4 * (i % 3), 1.2 + 0.5 * (i // 3), i * 1.1)
    out: list[tuple[float, ...]] = []
    for frame in range(240):
        commands = {}
        for i, key in enumerate(keys):
            r = sim.robot(key)
            gx, gy = FIELD.wall_x_m - 0.2 - 0.5 * r.x, FIELD.wall_y_m - 0.2
            d = math.hypot(gx - r.x, gy - r.y) or 1.0
            turn = (i - 2.5) * math.cos(frame / 30)
            commands[key] = towards(r, 3.0 * (gx - r.x) / d, 3.0 * (gy - r.y) / d, turn)
        step(sim, commands)
        out.extend((r.x, r.y, r.heading, r.vx, r.vy, r.omega) for r in sim.robots())
    return out


def test_crowded_robots_give_identical_floats_twice() -> None:
    assert crowd_trial() == crowd_trial()


def test_commands_for_an_unknown_robot_are_refused_by_name() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    with pytest.raises(KeyError, match="THEIRS"):
        sim.set_commands({THEM: RobotCommand(forward_mps=1.0)})


def test_a_robot_without_a_command_brakes_to_a_stop() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    for _ in run_frames(sim, 30, {US: RobotCommand(forward_mps=2.0)}):
        pass
    assert sim.robot(US).vx > 1.5
    for _ in run_frames(sim, 60):
        pass
    r = sim.robot(US)
    assert abs(r.vx) < 1e-6 and abs(r.vy) < 1e-6 and abs(r.omega) < 1e-6


def test_crowded_robots_never_overlap_each_other_or_walls() -> None:
    trial = crowd_trial()
    states = [RobotState(Team.OURS, 0, *row) for row in trial[-6 * 60 :]]
    for frame in range(0, len(states), 6):
        robots = states[frame : frame + 6]
        for i, a in enumerate(robots):
            assert wall_overlap_m(a) < OVERLAP_LIMIT_M
            for b in robots[i + 1 :]:
                assert robot_overlap_m(a, b) < OVERLAP_LIMIT_M
    last = states[-6:]
    assert any(wall_overlap_m(r, grown_m=OVERLAP_LIMIT_M) > 0.0 for r in last)  # one pressed on the wall
    assert any(robot_overlap_m(a, b, grown_m=OVERLAP_LIMIT_M) > 0.0 for a in last for b in last if a is not b)


# ------------------------------------------------------------------------------ dribbler


def test_dribbler_carries_the_ball_accelerating_and_turning() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -1.0, 0.0, 0.0)
    place_ball_in_mouth(sim, US)
    step(sim, {US: RobotCommand(dribble=True)})
    assert sim.possession() == US
    speed = path = turned = worst = 0.0
    while path < 1.0:  # 3 m/s^2 up to 1.5 m/s, turning 90 degrees at up to 4 rad/s
        speed = min(speed + 3.0 * FRAME_S, 1.5)
        turn = min(4.0, (math.pi / 2 - turned) / FRAME_S)
        step(sim, {US: RobotCommand(forward_mps=speed, angular_radps=turn, dribble=True)})
        turned += turn * FRAME_S
        path += speed * FRAME_S
        worst = max(worst, mouth_distance_m(sim, US))
    while speed > 0.0:  # and stop at 3 m/s^2
        speed = max(speed - 3.0 * FRAME_S, 0.0)
        step(sim, {US: RobotCommand(forward_mps=speed, dribble=True)})
        worst = max(worst, mouth_distance_m(sim, US))
    assert sim.robot(US).heading == pytest.approx(math.pi / 2, abs=0.01)
    assert sim.possession() == US
    assert sim.ball_in_mouth(US)
    assert worst < 0.015


def test_dribbler_loses_the_ball_when_braking_far_harder() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, -3.0, 0.0, 0.0)
    place_ball_in_mouth(sim, US)
    speed = 0.0
    for _ in range(60):
        speed = min(speed + 3.0 * FRAME_S, 2.5)
        step(sim, {US: RobotCommand(forward_mps=speed, dribble=True)})
    assert sim.possession() == US
    for _ in run_frames(sim, 30, {US: RobotCommand(forward_mps=-3.0, dribble=True)}):
        pass  # full reverse: the robot brakes at its drive limit, far above 3 m/s^2
    assert sim.possession() is None
    assert mouth_distance_m(sim, US) > 0.1


def test_dribbler_loses_the_ball_when_rammed() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    sim.add_robot(Team.THEIRS, 0, MOUTH_M, -0.6, math.pi / 2)
    place_ball_in_mouth(sim, US)
    commands = {US: RobotCommand(dribble=True), THEM: RobotCommand(forward_mps=2.5)}
    for _ in run_frames(sim, 60, commands):
        pass
    assert sim.possession() != US
    assert mouth_distance_m(sim, US) > 0.1


def test_dribbler_lets_go_when_turned_off() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    place_ball_in_mouth(sim, US)
    for _ in run_frames(sim, 10, {US: RobotCommand(dribble=True)}):
        pass
    for _ in run_frames(sim, 30, {US: RobotCommand(forward_mps=-1.0)}):
        pass
    assert sim.possession() is None
    assert mouth_distance_m(sim, US) > 0.2


# ------------------------------------------------------------------------------ referee


@pytest.mark.parametrize(("direction", "team"), [(1.0, Team.THEIRS), (-1.0, Team.OURS)])
def test_goal_scored_in_their_goal_and_ours(direction: float, team: Team) -> None:
    sim = make_sim()
    sim.set_ball(direction * 3.5, 0.2, vx=direction * 3.0)
    assert sim.goal_scored() is None
    for _ in run_frames(sim, 120):
        if sim.goal_scored() is not None:
            break
    assert sim.goal_scored() is team
    assert not sim.ball_out_of_field()  # a goal is not an out
    assert abs(sim.ball().x) > FIELD.half_length_m + BC.radius_m


def test_no_goal_over_the_goal_or_beside_it() -> None:
    sim = make_sim()
    hl = FIELD.half_length_m
    sim.set_ball(hl + 0.1, 0.0, z=FIELD.goal_height_m + 0.05)
    assert sim.goal_scored() is None
    assert sim.ball_out_of_field()
    sim.set_ball(hl + 0.1, FIELD.goal_width_m / 2 + 0.1)
    assert sim.goal_scored() is None
    assert sim.ball_out_of_field()


def test_ball_out_of_field() -> None:
    sim = make_sim()
    r = BC.radius_m
    cases = {
        (0.0, 0.0): False,
        (0.0, FIELD.half_width_m + r * 0.5): False,  # on the line: still in
        (0.0, FIELD.half_width_m + r * 1.5): True,  # wholly over the touch line
        (-FIELD.half_length_m - r * 1.5, 1.0): True,  # over our goal line, beside the goal
        (FIELD.half_length_m + 0.1, 0.0): False,  # in their goal: a goal, not out
    }
    for (x, y), out in cases.items():
        sim.set_ball(x, y)
        assert sim.ball_out_of_field() is out, (x, y)


def test_possession() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    sim.add_robot(Team.THEIRS, 0, 1.0, 0.0, math.pi)
    sim.set_ball(0.5, 0.0)
    assert sim.possession() is None
    place_ball_in_mouth(sim, THEM)
    assert sim.possession() == THEM
    assert sim.ball_in_mouth(THEM) and not sim.ball_in_mouth(US)
    place_ball_in_mouth(sim, US)
    step(sim, {US: RobotCommand(dribble=True)})
    assert sim.possession() == US


def test_place_robot_teleports_and_stops() -> None:
    sim = make_sim()
    sim.add_robot(Team.OURS, 0, 0.0, 0.0, 0.0)
    for _ in run_frames(sim, 30, {US: RobotCommand(forward_mps=2.0)}):
        pass
    sim.place_robot(US, 1.0, -1.0, math.pi / 2)
    r = sim.robot(US)
    assert (r.x, r.y, r.heading, r.vx, r.vy, r.omega) == (1.0, -1.0, math.pi / 2, 0.0, 0.0, 0.0)
    step(sim, {})
    assert sim.robot(US).x == pytest.approx(1.0, abs=1e-9)
    assert [s.robot_id for s in sim.robots()] == [0] and sim.robot_keys() == [US]


def test_a_dropped_simulator_is_freed_at_once_even_with_the_ball_in_the_air() -> None:
    # No reference cycle: the garbage collector (which may run on any thread, even while
    # another space steps) never has to finalize a simulator's Chipmunk objects.
    import gc
    import weakref

    sim = make_sim()
    sim.set_ball(0.0, 0.0, z=0.1, vx=1.0, vz=1.0)
    for _ in run_frames(sim, 3):
        pass
    assert sim.ball().z > 0.0
    ref = weakref.ref(sim)
    gc.disable()
    try:
        del sim
        assert ref() is None
    finally:
        gc.enable()


def test_adds_and_removes_from_a_callback_inside_the_step_wait_until_it_is_over() -> None:
    # The substeps run under pymunk's lock: Chipmunk would abort on a change mid-step.
    sim = make_sim()
    sim.set_ball(0.0, 0.0, z=0.1, vx=1.0, vz=1.0)  # airborne: its Python callback runs each substep
    extra = pymunk.Body(1.0, 1.0)
    calls = []

    def callback(body: pymunk.Body, gravity, damping: float, dt: float) -> None:
        if not calls:
            sim._space.add(extra)  # inside the step: deferred
            assert extra not in sim._space.bodies
        calls.append(dt)

    sim._ball_body.velocity_func = callback
    step(sim, {})
    assert len(calls) == SYSTEM.loop.physics_substeps
    assert extra in sim._space.bodies  # done when the substeps were over
    sim._ball_body.velocity_func = lambda body, gravity, damping, dt: sim._space.remove(extra)
    step(sim, {})
    assert extra not in sim._space.bodies


def test_without_the_built_module_the_import_says_how_to_build_it_in_one_line() -> None:
    last = import_error(without_module("workbench.sim._native"), "workbench.sim.physics")
    assert last.startswith("ImportError: workbench.sim._native") and "uv pip install -e ." in last


def test_the_compiled_module_is_the_build_of_the_sources_beside_it() -> None:
    assert native.ffi.string(native.lib.native_source_hash()).decode() == native_build.source_hash()


def test_a_compiled_module_built_from_other_sources_is_refused_with_how_to_rebuild() -> None:
    last = import_error(
        "from workbench import native_build\nnative_build.source_hash = lambda: 'an edited native.c'",
        "workbench.sim.physics",
    )
    assert last.startswith("ImportError: workbench.sim._native was built from another native.c")
    assert "uv pip install -e ." in last


