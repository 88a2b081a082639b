"""Play files: the schema, its errors, ranges from the seed, and eventually/always/timeout."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest

from workbench.config.params import ParamsError
from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session, draw_setup

BASE = """
skill: still
timeout_s: 1.0
ball: {position: [[-1.0, 1.0], 0.5]}
ours:
  - {id: 0, position: [0.0, 0.0], heading_deg: 0, skill: still}
validations:
  - eventually: robot_near_point
    robot: 0
    point: [0.0, 0.0]
    distance_m: 0.05
"""

STILL = """
from workbench.api import Skill

class Still(Skill):
    def execute(self):
        me = self.me
        self.command.set_pose(me.x, me.y, me.heading)
"""


def play_problems(tmp_path: Path, text: str) -> list[str]:
    path = tmp_path / "p.yaml"
    path.write_text(textwrap.dedent(text))
    with pytest.raises(ParamsError) as info:
        load_play(path, skill_names={"still"})
    return [str(p) for p in info.value.problems]


@pytest.mark.parametrize(
    ("change", "expect"),
    [
        (("timeout_s: 1.0", "timeout_s: soon"), "'timeout_s': got 'soon', expected a number"),
        (("skill: still\n", "skill: missing\n"), "no skill 'missing'"),
        (("eventually: robot_near_point", "eventually: teleport"), "unknown validation 'teleport'"),
        (("    distance_m: 0.05\n", ""), "missing argument of robot_near_point"),
        (("    robot: 0\n", "    robot: 7\n"), "expected one of our robots' ids [0]"),
        (("[-1.0, 1.0]", "[1.0, -1.0]"), "range [lo, hi] with lo <= hi"),
        (("ours:", "ourz:"), "'ourz': unknown key"),
        (("heading_deg: 0", "heading_deg: 0, speed: 3"), "'ours[0].speed': unknown key"),
        (("    distance_m: 0.05\n", "    distance_m: 0.05\n    grace_s: 1\n"),
         "unknown argument of robot_near_point (allowed: robot, point, distance_m, hold_s)"),
    ],
)
def test_bad_play_names_key_and_line(tmp_path: Path, change: tuple[str, str], expect: str) -> None:
    problems = play_problems(tmp_path, BASE.replace(*change))
    assert any(expect in p for p in problems), problems
    assert all("p.yaml" in p for p in problems)


def test_ranges_are_drawn_from_the_seed(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(BASE)
    play = load_play(path)
    xs = {draw_setup(play, np.random.default_rng(seed)).ball[0] for seed in range(20)}
    assert len(xs) == 20 and all(-1.0 <= x <= 1.0 for x in xs)
    assert draw_setup(play, np.random.default_rng(5)).ball == draw_setup(play, np.random.default_rng(5)).ball


def run_play(workspace_factory, validations: str, timeout: float = 1.0) -> Session:
    text = BASE.split("validations:")[0].replace("timeout_s: 1.0", f"timeout_s: {timeout}")
    ws = workspace_factory({"skills/still.py": STILL, "plays/p.yaml": text + "validations:\n" + validations})
    session = Session(ws, load_play(ws.play_file("p"), skill_names={"still"}), seed=1)
    session.run_to_end()
    return session


def test_eventually_succeeds_at_the_first_frame_it_holds(workspace_factory) -> None:
    s = run_play(workspace_factory, "  - {eventually: robot_near_point, robot: 0, point: [0, 0], distance_m: 0.05}\n")
    assert s.outcome is Outcome.SUCCESS and s.frame_number == 1


def test_hold_s_needs_the_validation_to_keep_holding(workspace_factory) -> None:
    s = run_play(
        workspace_factory,
        "  - {eventually: robot_near_point, robot: 0, point: [0, 0], distance_m: 0.05, hold_s: 0.5}\n",
    )
    assert s.outcome is Outcome.SUCCESS and s.time_s == pytest.approx(0.5 + 1 / 60, abs=1e-6)


def test_always_fails_at_the_first_frame_it_does_not_hold(workspace_factory) -> None:
    s = run_play(
        workspace_factory,
        "  - {eventually: ball_in_goal, goal: theirs}\n"
        "  - {always: robot_near_point, robot: 0, point: [3, 0], distance_m: 0.1}\n",
    )
    assert s.outcome is Outcome.FAILURE and s.frame_number == 1
    assert "always robot_near_point" in s.reason


def test_timeout_when_eventually_never_holds(workspace_factory) -> None:
    s = run_play(workspace_factory, "  - {eventually: ball_in_goal, goal: theirs}\n", timeout=0.5)
    assert s.outcome is Outcome.TIMEOUT and s.frame_number == 30 and "ball_in_goal" in s.reason


def test_always_with_grace_fails_only_once_it_has_not_held_for_the_grace(workspace_factory) -> None:
    s = run_play(
        workspace_factory,
        "  - {eventually: ball_in_goal, goal: theirs}\n"
        "  - {always: robot_near_point, robot: 0, point: [3, 0], distance_m: 0.1, grace_s: 0.5}\n",
    )
    assert s.outcome is Outcome.FAILURE and s.time_s == pytest.approx(0.5 + 1 / 60, abs=1e-6)
    assert "always robot_near_point(robot=0, point=(3.0, 0.0), distance_m=0.1) (grace 0.5 s)" in s.reason


ROLLING = BASE.replace("ball: {position: [[-1.0, 1.0], 0.5]}",
                       "ball: {position: [0.0, 0.5], speed_mps: 1.0, direction_deg: 0}")


@pytest.mark.parametrize(("grace", "outcome"), [("", Outcome.FAILURE), (", grace_s: 1.0", Outcome.TIMEOUT)])
def test_a_lapse_shorter_than_the_grace_is_not_a_failure(workspace_factory, grace: str, outcome: Outcome) -> None:
    # The ball starts at 1 m/s and slows below 0.8 m/s well within a second.
    text = ROLLING.split("validations:")[0].replace("timeout_s: 1.0", "timeout_s: 1.5")
    validations = ("  - {eventually: ball_in_goal, goal: theirs}\n"
                   f"  - {{always: ball_speed_below, speed_mps: 0.8{grace}}}\n")
    ws = workspace_factory({"skills/still.py": STILL, "plays/p.yaml": text + "validations:\n" + validations})
    s = Session(ws, load_play(ws.play_file("p"), skill_names={"still"}), seed=1)
    s.run_to_end()
    assert s.outcome is outcome, s.reason
    if outcome is Outcome.FAILURE:
        assert s.frame_number == 1
    else:
        assert s.validation_status[1].holds  # the ball is below 0.8 m/s again: the lapse is over
