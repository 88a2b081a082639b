"""pull_ball_off_wall: a bumped or lost ball frustrates it; it comes in squarer, pulls slower."""

from __future__ import annotations

import math

import pytest
from helpers import play_session, step_until

from workbench.model.world import Team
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
    return play_session(workspace_factory, SKILLS, PLAY, name="wall")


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


def test_a_fast_ball_along_the_wall_is_not_its_job_and_it_holds_still(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    for _ in range(10):
        s.step()
    s.move_ball(0.5, 3.27, vx=1.5)
    s.step()
    assert not skill.is_valid()
    for _ in range(40):
        s.step()
        if skill.is_valid():
            break
        r = s.sim.robot((Team.OURS, 0))
    assert math.hypot(r.vx, r.vy) < 0.05, "it stops rather than chase the ball along the wall"


END_WALL_A = """
skill: pull_ball_off_wall
division: A
timeout_s: 12
ball:
  position: [6.26, 2.5]
ours:
  - id: 0
    position: [5.0, 1.5]
    heading_deg: 0
    skill: pull_ball_off_wall
validations:
  - eventually: skill_finished
    robot: 0
"""


def test_in_division_a_it_pulls_an_end_wall_ball_back_inside_the_goal_line(workspace_factory) -> None:
    s = play_session(workspace_factory, SKILLS, END_WALL_A, name="end")
    skill = s.assigned_skill(0)
    f = s.system.field
    assert f.goal_boundary_width_m > f.boundary_width_m  # 0.6 m behind the goal line in A
    assert f.wall_x_m - 6.26 < skill.params.wall_threshold_m  # on the end wall, and 0.26 m beyond the goal line
    step_until(s, lambda: skill.is_finished(), 11.0)
    ball = s.sim.ball()
    assert ball.x <= f.half_length_m, "finished only once the ball is back over the goal line"
    assert s.sim.possession() == (Team.OURS, 0)


@pytest.mark.parametrize("ball", ["[6.45, 2.5]", "[6.4, -2.0]"])
def test_in_division_a_it_lines_up_for_a_ball_deep_behind_the_goal_line(workspace_factory, ball: str) -> None:
    # 0.4-0.45 m behind the goal line: the line-up spot lies in the run-off, where navigation lets
    # only a target within 0.35 m of the ball go (a spot 0.35 m out sat at the line's clamp).
    s = play_session(workspace_factory, SKILLS, END_WALL_A.replace("[6.26, 2.5]", ball), name="end")
    skill = s.assigned_skill(0)
    f = s.system.field
    assert s.sim.ball().x - f.half_length_m > 0.35
    step_until(s, lambda: skill.is_finished(), 8.0)
    assert s.sim.ball().x <= f.half_length_m
    assert s.sim.possession() == (Team.OURS, 0)
