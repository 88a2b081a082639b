"""Navigation beneath the Destination (workbench/runtime/navigation.py, ``navigate`` in native.c):
the planner's invariants on the real simulator, a skill that opts out, the field boundary, the
``avoid_ball`` and ``avoid_defense_areas`` flags (each against the same way without it), and
skill errors in ``run --json``."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.navigation import PLAY_MARGIN_M, ROBOT_CLEARANCE_M, ROBOT_ZONE_M, run_off_m
from workbench.runtime.runner import Outcome, Session

# A skill that drives to a configured point; it opts out of avoiding robots when told to, and
# asks to go round the ball or keep out of the defense areas when told to (every frame).
GOTO = """
from workbench.api import Skill


class Goto(Skill):
    def configure(self, *, point, contact=False, avoid_ball=False, avoid_defense_areas=False):
        self.point = (float(point[0]), float(point[1]))
        self.contact = bool(contact)
        self.avoid_ball = bool(avoid_ball)
        self.avoid_defense_areas = bool(avoid_defense_areas)

    def execute(self):
        self.command.set_pose(self.point[0], self.point[1], 0.0)
        if self.contact:
            self.command.avoid_robots = False
        if self.avoid_ball:
            self.command.avoid_ball = True
        if self.avoid_defense_areas:
            self.command.avoid_defense_areas = True
"""

RAISER = """
from workbench.api import Skill


class Raiser(Skill):
    def execute(self):
        if self.frame.time_s > 0.1:
            raise ZeroDivisionError("on purpose")
"""


def goto_play(point: tuple[float, float], *, start=(-2.0, 0.0), opponents=(), contact=False, timeout_s=6.0) -> str:
    lines = [
        "skill: goto",
        f"timeout_s: {timeout_s}",
        "ball: {position: [0.0, 2.5]}",
        "ours:",
        f"  - {{id: 0, position: [{start[0]}, {start[1]}], heading_deg: 0, skill: goto,"
        f" args: {{point: [{point[0]}, {point[1]}], contact: {str(contact).lower()}}}}}",
    ]
    if opponents:
        lines.append("theirs:")
        for i, (x, y) in enumerate(opponents):
            lines.append(f"  - {{id: {i}, position: [{x}, {y}], heading_deg: 180, behaviour: static}}")
    lines += ["validations:", f"  - {{eventually: robot_near_point, robot: 0, point: [{point[0]}, {point[1]}],"
              " distance_m: 0.02, hold_s: 0.2}"]
    return "\n".join(lines) + "\n"


def session_of(workspace_factory, text: str, name: str = "ws") -> Session:
    ws = workspace_factory(
        {"skills/goto.py": GOTO, "params/goto.yaml": "{}\n", "plays/goto.yaml": text}, name=name
    )
    play = load_play(ws.play_file("goto"), skill_names=set(ws.skills().classes))
    return Session(ws, play, seed=1)


def seg_distance(px: float, py: float, a: tuple[float, float], b: tuple[float, float]) -> float:
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((px - a[0]) * dx + (py - a[1]) * dy) / length2))
    return math.hypot(px - (a[0] + t * dx), py - (a[1] + t * dy))


def path_length(path: list[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in zip(path, path[1:], strict=False))


def test_no_planned_path_goes_through_a_robot_and_the_robot_gets_there(workspace_factory) -> None:
    s = session_of(workspace_factory, goto_play((2.0, 0.0), opponents=[(0.0, 0.0), (0.6, 0.25)]))
    reach = 2 * s.system.robot.radius_m + ROBOT_CLEARANCE_M
    closest = math.inf
    detoured = False
    while s.outcome is None:
        s.step()
        path = s.navigation.path((Team.OURS, 0))
        detoured |= len(path) == 3
        me = s.robots[(Team.OURS, 0)]
        for key in ((Team.THEIRS, 0), (Team.THEIRS, 1)):
            o = s.robots[key]
            closest = min(closest, math.hypot(me.x - o.x, me.y - o.y))
            if math.hypot(me.x - o.x, me.y - o.y) > reach:  # (from inside its reach it may leave)
                for a, b in zip(path, path[1:], strict=False):
                    assert seg_distance(o.x, o.y, a, b) >= reach - 1e-6, (s.time_s, path, key)
    assert s.outcome is Outcome.SUCCESS, s.reason
    assert detoured
    assert closest > 2 * s.system.robot.radius_m + 0.01  # never touched


def test_nothing_in_the_way_the_path_is_the_straight_line(workspace_factory) -> None:
    s = session_of(workspace_factory, goto_play((2.0, 1.0), opponents=[(0.0, -2.0)]))
    travelled, last = 0.0, None
    while s.outcome is None:
        s.step()
        path = s.navigation.path((Team.OURS, 0))
        assert len(path) == 2 and path[1] == pytest.approx((2.0, 1.0))
        me = s.robots[(Team.OURS, 0)]
        if last is not None:
            travelled += math.hypot(me.x - last[0], me.y - last[1])
        last = (me.x, me.y)
    assert s.outcome is Outcome.SUCCESS
    straight = math.hypot(2.0 - -2.0, 1.0 - 0.0)
    assert straight - 0.03 <= travelled <= straight * 1.02


def test_no_path_is_planned_before_the_first_frame(workspace_factory) -> None:
    # A frame before any step (the page's first view of a play) shows no planned path: not one
    # to wherever navigation's unwritten output points (the field's centre).
    s = session_of(workspace_factory, goto_play((3.0, 1.0), start=(-3.0, 0.0)))
    s.every_part = True
    assert s.frame().paths == {0: []}
    s.step()
    assert s.frame().paths[0][-1] == pytest.approx((3.0, 1.0))


def test_it_replans_when_an_obstacle_moves_onto_the_way_and_off_it(workspace_factory) -> None:
    s = session_of(workspace_factory, goto_play((3.0, 0.0), start=(-3.0, 0.0), opponents=[(0.0, -2.5)]))
    for _ in range(10):
        s.step()
    assert len(s.navigation.path((Team.OURS, 0))) == 2
    s.move_robot((Team.THEIRS, 0), 0.5, 0.0, math.pi)  # onto the straight way
    s.step()
    path = s.navigation.path((Team.OURS, 0))
    assert len(path) == 3
    assert seg_distance(0.5, 0.0, path[0], path[1]) >= 0.2 and seg_distance(0.5, 0.0, path[1], path[2]) >= 0.2
    # Its detour is not much longer than the straight way.
    assert path_length(path) < 1.2 * math.dist(path[0], path[2])
    s.move_robot((Team.THEIRS, 0), 0.5, -2.5, math.pi)  # and away again
    s.step()
    assert len(s.navigation.path((Team.OURS, 0))) == 2


def test_a_moving_robot_is_avoided_where_it_will_be(workspace_factory) -> None:
    text = goto_play((3.0, 0.0), start=(-3.0, 0.0), opponents=[(-1.0, -1.6)])
    s = session_of(workspace_factory, text)
    s.step()
    assert len(s.navigation.path((Team.OURS, 0))) == 2  # standing there, it is clear of the way
    # Moving at 1.6 m/s it crosses the straight way in about the second the robot needs to get there.
    s = session_of(workspace_factory, text, name="ws2")
    robots = [replace(r, vy=1.6) if r.team is Team.THEIRS else r for r in s.robot_list]
    s.restore_world(s.ball, robots)
    s.step()
    assert len(s.navigation.path((Team.OURS, 0))) == 3


def test_a_skill_that_opts_out_drives_straight_into_contact(workspace_factory) -> None:
    s = session_of(workspace_factory, goto_play((0.0, 0.0), opponents=[(0.12, 0.0)], contact=True))
    ignored = s.destinations[0]
    closest = math.inf
    for _ in range(150):
        s.step()
        assert len(s.navigation.path((Team.OURS, 0))) == 2
        me, o = s.robots[(Team.OURS, 0)], s.robots[(Team.THEIRS, 0)]
        closest = min(closest, math.hypot(me.x - o.x, me.y - o.y))
    assert closest < 2 * s.system.robot.radius_m + 0.005  # touching
    assert ignored.avoid_robots is True  # the flag holds one frame: the defaults are back after it
    # The same without opting out: it stops short, a clearance away.
    s = session_of(workspace_factory, goto_play((-0.5, 0.0), opponents=[(0.12, 0.0)]), name="ws2")
    for _ in range(150):
        s.step()
    me, o = s.robots[(Team.OURS, 0)], s.robots[(Team.THEIRS, 0)]
    assert math.hypot(me.x - o.x, me.y - o.y) > 2 * s.system.robot.radius_m + 0.01


@pytest.mark.parametrize("target", [(6.0, 1.5), (6.0, 0.2), (1.0, -4.0), (-5.5, 3.8)])
def test_a_target_outside_the_field_is_kept_inside_it(workspace_factory, target) -> None:
    s = session_of(workspace_factory, goto_play(target, start=(0.0, 0.0), timeout_s=4.0))
    f = s.system.field
    while s.outcome is None:
        s.step()
        end = s.navigation.path((Team.OURS, 0))[-1]
        assert f.in_field(end[0], end[1], PLAY_MARGIN_M + 1e-9)
        me = s.robots[(Team.OURS, 0)]
        assert f.in_field(me.x, me.y, PLAY_MARGIN_M + 0.03), (s.time_s, me)
        if abs(me.y) < f.goal_width_m / 2 + s.system.robot.radius_m:
            assert abs(me.x) <= f.half_length_m + 0.03  # not into the goal (0.18 m deep)
    # It went as far as it may, toward the target, and stays there.
    end = s.navigation.path((Team.OURS, 0))[-1]
    me = s.robots[(Team.OURS, 0)]
    assert math.hypot(me.x - end[0], me.y - end[1]) < 0.02


def test_a_target_at_a_ball_by_the_wall_may_use_the_run_off(workspace_factory) -> None:
    text = goto_play((2.3, 3.2), start=(2.3, 2.0), timeout_s=3.0).replace("[0.0, 2.5]", "[2.0, 3.25]")
    s = session_of(workspace_factory, text)
    f = s.system.field
    run_off_x, run_off = run_off_m(s.system)
    assert PLAY_MARGIN_M < run_off < f.boundary_width_m - s.system.robot.radius_m
    assert run_off_x - run_off == pytest.approx(f.goal_boundary_width_m - f.boundary_width_m)  # each axis its own
    while s.outcome is None:
        s.step()
    end = s.navigation.path((Team.OURS, 0))[-1]
    assert s.outcome is Outcome.SUCCESS, s.reason
    assert end == pytest.approx((2.3, 3.2))  # near the ball: beyond PLAY_MARGIN_M, short of the wall
    assert f.half_width_m + run_off > 3.2


def test_a_robot_far_from_a_ball_by_the_wall_comes_through_the_field(workspace_factory) -> None:
    # The same target at the ball by the wall, from 3.3 m along it: the run-off opens only near the ball.
    text = goto_play((2.3, 3.2), start=(-1.0, 2.9), timeout_s=5.0).replace("[0.0, 2.5]", "[2.0, 3.25]")
    s = session_of(workspace_factory, text)
    f = s.system.field
    went_out = False
    while s.outcome is None:
        s.step()
        me, b = s.robots[(Team.OURS, 0)], s.ball
        if not f.in_field(me.x, me.y, PLAY_MARGIN_M + 0.02):
            went_out = True
            assert math.hypot(me.x - b.x, me.y - b.y) <= ROBOT_ZONE_M + 0.05, (s.time_s, me)
    assert s.outcome is Outcome.SUCCESS, s.reason
    assert went_out  # it did use the run-off, once near the ball


def test_two_robots_sent_to_one_spot_do_not_both_aim_at_it(workspace_factory) -> None:
    text = goto_play((1.0, 0.0), start=(-1.0, 0.5), timeout_s=4.0).replace(
        "validations:",
        "  - {id: 1, position: [-1.0, -0.5], heading_deg: 0, skill: goto, args: {point: [1.0, 0.0]}}\nvalidations:",
    )
    s = session_of(workspace_factory, text)
    reach = 2 * s.system.robot.radius_m + ROBOT_CLEARANCE_M
    for _ in range(240):
        s.step()
    a, b = s.robots[(Team.OURS, 0)], s.robots[(Team.OURS, 1)]
    ends = [s.navigation.path((Team.OURS, i))[-1] for i in (0, 1)]
    assert math.dist(*ends) >= reach - 1e-9  # one has the spot, the other the place beside it
    # One is at the spot (within a radius: each target also keeps off the other's body).
    assert min(math.dist(ends[0], (1.0, 0.0)), math.dist(ends[1], (1.0, 0.0))) < s.system.robot.radius_m
    assert math.hypot(a.x - b.x, a.y - b.y) >= reach - 0.02  # and they stand apart, not shoving


def test_a_robot_out_in_the_run_off_comes_straight_back_in_first(workspace_factory) -> None:
    # Left in the run-off by the touch line, its target in the field 2 m along: it comes in, then goes.
    text = goto_play((2.0, 2.0), start=(0.0, 3.2), timeout_s=4.0).replace("[0.0, 2.5]", "[-3.0, 0.0]")
    s = session_of(workspace_factory, text)
    f = s.system.field
    while s.outcome is None:
        s.step()
        me = s.robots[(Team.OURS, 0)]
        if abs(me.y) > f.half_width_m + PLAY_MARGIN_M + 0.03:
            assert abs(me.x) < 0.1, (s.time_s, me)  # straight in, not along the run-off
    assert s.outcome is Outcome.SUCCESS, s.reason


def test_run_json_carries_every_skill_error(workspace_factory, tmp_path: Path) -> None:
    play = """
skill: raiser
timeout_s: 1
ball: {position: [0.0, 0.0]}
ours:
  - {id: 0, position: [-1.0, 0.0], heading_deg: 0, skill: raiser}
  - {id: 1, position: [-1.0, 1.0], heading_deg: 0, skill: raiser}
validations:
  - {eventually: robot_near_ball, robot: 0, distance_m: 0.01}
"""
    ws = workspace_factory({"skills/raiser.py": RAISER, "params/raiser.yaml": "{}\n", "plays/raiser.yaml": play})
    out = subprocess.run(
        [sys.executable, "-m", "workbench.cli", "run", "raiser", "--trials", "2", "--seed", "3", "--json",
         "--workers", "1", "--workspace", str(ws.root)],
        capture_output=True, text=True, check=True,
    )
    data = json.loads(out.stdout)
    assert data["errors"] == 4 and data["trials_with_errors"] == 2
    for trial in data["trials_detail"]:
        errors = trial["errors"]
        assert [e["robot_id"] for e in errors] == [0, 1]
        for e in errors:
            assert e["skill"] == "raiser" and e["hook"] == "execute"
            assert e["exception"] == "ZeroDivisionError: on purpose"
            assert "raiser.py" in e["where"] and "in execute" in e["where"]
            assert e["frame"] == 7  # the first frame past 0.1 s
    readable = subprocess.run(
        [sys.executable, "-m", "workbench.cli", "run", "raiser", "--trials", "2", "--seed", "3",
         "--workers", "1", "--workspace", str(ws.root)],
        capture_output=True, text=True,
    )
    assert "skill errors in 2 trials (4 in all)" in readable.stdout


def flags_play(point, *, start, ball, flag: str, on: bool, timeout_s: float = 6.0) -> str:
    """goto_play with the ball at ``ball`` and the skill's ``flag`` (avoid_ball or
    avoid_defense_areas) set every frame when ``on``."""
    text = goto_play(point, start=start, timeout_s=timeout_s).replace("[0.0, 2.5]", f"[{ball[0]}, {ball[1]}]")
    return text.replace("contact: false}", f"contact: false, {flag}: {str(on).lower()}}}")


def closest_to_ball(s: Session) -> tuple[float, float]:
    """Run to the end: (closest the robot's centre came to the ball's, how far the ball moved)."""
    b0 = s.sim.ball()
    closest = math.inf
    while s.outcome is None:
        s.step()
        me, b = s.robots[(Team.OURS, 0)], s.sim.ball()
        closest = min(closest, math.hypot(me.x - b.x, me.y - b.y))
    b = s.sim.ball()
    return closest, math.hypot(b.x - b0.x, b.y - b0.y)


def test_avoid_ball_goes_round_a_ball_on_the_straight_way_and_gets_there(workspace_factory) -> None:
    text = flags_play((2.0, 0.0), start=(-2.0, 0.0), ball=(0.0, 0.02), flag="avoid_ball", on=True)
    s = session_of(workspace_factory, text)
    touch = s.system.robot.radius_m + s.system.ball.radius_m
    closest, moved = closest_to_ball(s)
    assert s.outcome is Outcome.SUCCESS, s.reason
    assert closest > touch + 0.02, closest
    assert moved < 1e-3  # never touched
    # Without the flag the ball is no obstacle: it drives straight at it and knocks it on.
    s = session_of(workspace_factory, flags_play((2.0, 0.0), start=(-2.0, 0.0), ball=(0.0, 0.02),
                                                 flag="avoid_ball", on=False), name="ws2")
    closest, moved = closest_to_ball(s)
    assert closest < touch + 0.005 and moved > 0.1, (closest, moved)


def test_avoid_ball_holds_for_the_frame_it_is_said_in(workspace_factory) -> None:
    s = session_of(workspace_factory, flags_play((2.0, 0.0), start=(-2.0, 0.0), ball=(0.0, 0.02),
                                                 flag="avoid_ball", on=True))
    s.step()
    assert len(s.navigation.path((Team.OURS, 0))) == 3  # round the ball
    assert s.destinations[0].avoid_ball is False  # the default is back once navigation read it


def defense_intrusion(s: Session) -> float:
    """Run to the end: the deepest the robot's centre got into a defense area grown by its radius."""
    f, r = s.system.field, s.system.robot.radius_m
    deepest = -math.inf
    while s.outcome is None:
        s.step()
        me = s.robots[(Team.OURS, 0)]
        for ours in (True, False):
            if f.in_defense_area(me.x, me.y, ours=ours, margin_m=r):
                front = abs(me.x) - (f.half_length_m - f.defense_area_depth_m - r)
                deepest = max(deepest, min(front, f.defense_area_width_m / 2 + r - abs(me.y)))
    return deepest


@pytest.mark.parametrize("side", [1.0, -1.0])  # their defense area, ours
def test_avoid_defense_areas_keeps_the_centre_out_of_the_grown_area_on_a_way_across_it(workspace_factory, side) -> None:
    # From one side of a defense area (|x| 3.5..4.5, |y| <= 1) to the other, close to the goal line.
    way = dict(start=(3.9 * side, -1.6), ball=(0.0, 2.5), flag="avoid_defense_areas")
    s = session_of(workspace_factory, flags_play((3.9 * side, 1.6), on=True, **way))
    assert defense_intrusion(s) == -math.inf
    assert s.outcome is Outcome.SUCCESS, s.reason
    s = session_of(workspace_factory, flags_play((3.9 * side, 1.6), on=False, **way), name="ws2")
    assert defense_intrusion(s) > 0.3  # straight through it
    assert s.outcome is Outcome.SUCCESS, s.reason


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_avoid_defense_areas_moves_a_target_inside_the_area_out_of_it(workspace_factory, side) -> None:
    target = (4.0 * side, 0.3)
    way = dict(start=(2.0 * side, 0.3), ball=(0.0, 2.5), flag="avoid_defense_areas", timeout_s=3.0)
    s = session_of(workspace_factory, flags_play(target, on=True, **way))
    f, r = s.system.field, s.system.robot.radius_m
    assert f.in_defense_area(*target, ours=side < 0)
    assert defense_intrusion(s) == -math.inf
    end = s.navigation.path((Team.OURS, 0))[-1]
    me = s.robots[(Team.OURS, 0)]
    assert not f.in_defense_area(end[0], end[1], ours=side < 0, margin_m=r)
    assert math.hypot(me.x - end[0], me.y - end[1]) < 0.02  # it waits there, at the area's edge
    assert abs(end[0]) == pytest.approx(f.half_length_m - f.defense_area_depth_m - r, abs=0.05)  # in front of it
    # Without the flag it goes in, onto the target.
    s = session_of(workspace_factory, flags_play(target, on=False, **way), name="ws2")
    s.run_to_end()
    assert s.outcome is Outcome.SUCCESS, s.reason
    me = s.robots[(Team.OURS, 0)]
    assert math.hypot(me.x - target[0], me.y - target[1]) < 0.03


def test_a_robot_inside_a_defense_area_leaves_it_without_cutting_through(workspace_factory) -> None:
    # Pushed 4 cm into the grown area, its target beyond the far side: out and round, never deeper.
    way = dict(start=(3.45, -0.9), ball=(0.0, 2.5), flag="avoid_defense_areas")
    s = session_of(workspace_factory, flags_play((3.9, 1.6), on=True, **way))
    f, r = s.system.field, s.system.robot.radius_m
    start_depth = 3.45 - (f.half_length_m - f.defense_area_depth_m - r)
    assert f.in_defense_area(3.45, -0.9, ours=False, margin_m=r)
    assert defense_intrusion(s) < start_depth + 0.02
    assert s.outcome is Outcome.SUCCESS, s.reason
    s = session_of(workspace_factory, flags_play((3.9, 1.6), on=False, **way), name="ws2")
    assert defense_intrusion(s) > start_depth + 0.2  # straight through it
