"""juke_around_opponent: a technique that runs out of time frustrates it and it switches technique
(the 2002 evaluate/update); losing the ball frustrates it and it carries slower."""

from __future__ import annotations

import math

from helpers import REPO, play_session, repo_skill_files, step_until

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session

SKILLS = ("juke_around_opponent", "move_to_ball")

PLAY = """
skill: juke_around_opponent
timeout_s: 12
ball:
  position: [-1.0, 0.0]
ours:
  - id: 0
    position: [-1.6, 0.0]
    heading_deg: 0
    skill: juke_around_opponent
    args: {target: [2.0, 0.0]}
theirs:
  - id: 0
    position: [0.5, 0.0]
    heading_deg: 180
    behaviour: {BEHAVIOUR}
    speed_mps: {SPEED}
    distance_m: 0.4
params:
  juke_around_opponent: {max_technique_time_s: {MAX_TIME}}
validations:
  - eventually: ball_near_point
    point: [2.0, 0.0]
    distance_m: 0.2
"""


def session(workspace_factory, behaviour: str = "block", speed: float = 3.0, max_time_s: float = 1.5) -> Session:
    files = repo_skill_files(*SKILLS)
    play = PLAY.replace("{BEHAVIOUR}", behaviour).replace("{SPEED}", str(speed)).replace("{MAX_TIME}", str(max_time_s))
    files["plays/juke.yaml"] = play
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("juke")), seed=1)


def test_it_gets_past_a_standing_defender(workspace_factory) -> None:
    s = session(workspace_factory, behaviour="static", speed=1.0, max_time_s=3.0)
    skill = s.assigned_skill(0)
    assert skill.is_valid()  # the defender is in the way
    step_until(s, skill.is_finished, 6.0)
    assert skill.switches == 0 and skill.technique.value == "fake"
    assert s.run_to_end().outcome is Outcome.SUCCESS


def test_a_technique_that_runs_out_of_time_frustrates_it_and_it_switches_technique(workspace_factory) -> None:
    # A defender as quick as the robot, keeping between the ball and the goal: no fake beats it.
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.technique is not None, 3.0)
    first = skill.technique
    step_until(s, lambda: skill.last_evaluation is False, 3.0)
    assert skill.switches == 1
    assert skill.technique is not first
    assert skill.bias()[first] < skill.bias()[skill.technique]  # the failed one was punished
    assert skill.state.value in ("cut", "spin")  # the new technique's first step
    assert skill.technique_since_s == s.vision.current.time_s  # with its own time from now


def test_losing_the_ball_frustrates_it_and_it_carries_slower(workspace_factory) -> None:
    s = session(workspace_factory, behaviour="static", speed=1.0, max_time_s=3.0)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.technique is not None, 3.0)
    speed = skill.speed()
    b = s.sim.ball()
    s.move_ball(b.x, b.y + 0.6)  # knocked off the dribbler
    step_until(s, lambda: skill.last_evaluation is False, 1.0)
    assert skill.losses == 1 and skill.speed() < speed
    assert skill.state.value == "get ball"
    assert s.run_to_end().outcome is Outcome.SUCCESS



def test_against_a_close_defender_the_cut_never_crosses_its_front(workspace_factory) -> None:
    """The edge play's seed 3 (defender 0.5 m beyond the ball): the fake went to one side and the
    cut came back across the defender's front, into it; now it goes on past the side it is on."""
    play = (REPO / "plays" / "juke_around_opponent_edge_close.yaml").read_text()
    s = play_session(workspace_factory, SKILLS, play, name="close", seed=3)
    skill = s.assigned_skill(0)
    closest = math.inf
    while s.outcome is None and s.frame_number < 12 * 60:
        s.step()
        d, b = s.sim.robot((Team.THEIRS, 0)), s.sim.ball()
        closest = min(closest, math.hypot(d.x - b.x, d.y - b.y))
    assert s.outcome is Outcome.SUCCESS and skill.losses == 0
    assert closest > skill.params.cross_gap_m / 2  # the ball kept well clear of the defender
