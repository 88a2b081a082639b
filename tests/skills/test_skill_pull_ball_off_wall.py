"""pull_ball_off_wall: a bumped or lost ball frustrates it; it comes in squarer, pulls slower."""

from __future__ import annotations

from helpers import repo_skill_files, step_until

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

SKILLS = ("pull_ball_off_wall", "pull_ball_off_corner")

PLAY = """
skill: pull_ball_off_wall
timeout_s: 10
ball:
  position: [0.5, 3.27]
ours:
  - id: 0
    position: [-0.5, 2.2]
    heading_deg: 0
    skill: pull_ball_off_wall
validations:
  - eventually: skill_finished
    robot: 0
"""


def session(workspace_factory) -> Session:
    files = repo_skill_files(*SKILLS)
    files["plays/wall.yaml"] = PLAY
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("wall")), seed=1)


def test_bumping_the_ball_away_frustrates_it_and_it_comes_in_squarer_and_slower(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "creep in", 4.0)
    angle, creep = skill.angle_deg(), skill.creep_speed()
    # The ball squirts along the wall before the dribbler has it (a glancing touch).
    b = s.sim.ball()
    s.move_ball(b.x + 0.12, b.y)
    step_until(s, lambda: skill.last_evaluation is False, 0.5)
    assert skill.bumps == 1
    assert skill.angle_deg() < angle
    assert skill.creep_speed() < creep
    assert skill.state.value == "go to stand-off"
    # With the new approach it still gets the ball off the wall.
    step_until(s, lambda: skill.is_finished(), 6.0)


def test_losing_the_ball_while_pulling_frustrates_it_and_it_pulls_slower(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "pull", 5.0)
    pull = skill.pull_speed()
    # The ball is stripped off the dribbler (back against the wall, further along).
    s.move_ball(1.2, 3.27)
    step_until(s, lambda: skill.last_evaluation is False, 0.5)
    assert skill.losses == 1
    assert skill.pull_speed() < pull
    step_until(s, lambda: skill.is_finished(), 8.0)
    assert s.sim.possession() == (Team.OURS, 0)
