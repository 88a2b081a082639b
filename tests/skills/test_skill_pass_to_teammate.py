"""pass_to_teammate: the kick is sized for the distance; a pass that stops short frustrates it
and it passes harder next time."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest
from helpers import repo_skill_files, step_until

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session

REPO = Path(__file__).resolve().parents[2]
SKILLS = ("pass_to_teammate", "receive_pass", "move_to_ball", "intercept_ball")

PLAY = """
skill: pass_to_teammate
timeout_s: 10
ball:
  position: [-1.0, 0.0]
ours:
  - id: 0
    position: [-1.5, 0.3]
    heading_deg: 0
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [2.0, 0.5]
    heading_deg: 180
{RECEIVER}
params:
  pass_to_teammate: {PARAMS}
validations:
  - eventually: robot_has_ball
    robot: 1
    hold_s: 0.3
"""


RECEIVE = """    skill: receive_pass
    args: {passer_id: 0}"""


def session(workspace_factory, params: str = "{}", receiver: str = RECEIVE) -> Session:
    files = repo_skill_files(*SKILLS)
    files["plays/pass.yaml"] = PLAY.replace("{PARAMS}", params).replace(
        "{RECEIVER}\n", receiver + "\n" if receiver else ""
    )
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("pass")), seed=1)


def skill_module():
    spec = importlib.util.spec_from_file_location(
        "pass_to_teammate_under_test", REPO / "skills" / "pass_to_teammate.py"
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("distance_m", [0.5, 1.5, 3.0, 6.0])
@pytest.mark.parametrize("arrive_mps", [0.5, 1.5, 3.0])
def test_the_kick_speed_makes_the_ball_arrive_at_the_asked_speed(distance_m: float, arrive_mps: float) -> None:
    m = skill_module()
    v0 = m.kick_speed_for(arrive_mps, distance_m, 3.0, 0.35)
    assert m.ball_speed_after(v0, distance_m, 3.0, 0.35) == pytest.approx(arrive_mps, abs=1e-6)


def test_the_pass_arrives_at_about_the_arrival_speed(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "passed", 4.0)
    receiver = s.sim.robot((Team.OURS, 1))
    # Where the ball comes within a mouth of the receiver, it rolls at about the speed asked for.
    step_until(s, lambda: abs(s.sim.ball().x - receiver.x) < 0.3, 4.0)
    b = s.sim.ball()
    assert (b.vx**2 + b.vy**2) ** 0.5 == pytest.approx(skill.arrive_speed(), abs=0.35)
    assert s.run_to_end().outcome is Outcome.SUCCESS
    assert skill.is_finished() and skill.short_passes == skill.long_passes == 0


@pytest.mark.parametrize(("moved_m", "result"), [(2.5, "short"), (-1.5, "long")])
def test_a_pass_that_stops_short_or_runs_long_frustrates_it_and_it_adapts_the_speed(
    workspace_factory, moved_m: float, result: str
) -> None:
    # A receiver that just stands there (no skill); once the ball is on its way it is moved
    # away (the pass stops short of it) or closer (the pass runs past it).
    s = session(workspace_factory, receiver="", params="{arrive_speed_mps: 1.0}")
    skill = s.assigned_skill(0)
    arrive = skill.arrive_speed()
    step_until(s, lambda: skill.state.value == "passed", 4.0)
    r = s.sim.robot((Team.OURS, 1))
    s.move_robot((Team.OURS, 1), r.x + moved_m, r.y, r.heading)
    s.destinations[1].set_pose(r.x + moved_m, r.y, r.heading)  # and it stays there
    step_until(s, lambda: skill.last_evaluation is False, 8.0)
    assert skill.state.value == "missed"
    step = skill.params.arrive_speed_step_mps
    if result == "short":
        assert skill.short_passes == 1 and skill.arrive_speed() == pytest.approx(arrive + step)
    else:
        assert skill.long_passes == 1 and skill.arrive_speed() == pytest.approx(arrive - step)
