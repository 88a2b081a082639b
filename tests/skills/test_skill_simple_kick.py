"""simple_kick: a ball it cannot get behind (on a wall) goes to pull_ball_off_wall first, then it shoots."""

from __future__ import annotations

import math

from helpers import play_session, step_until

from workbench.runtime.runner import Outcome

SKILLS = ("simple_kick", "move_to_ball", "pull_ball_off_wall", "pull_ball_off_corner")

PLAY = """
skill: simple_kick
timeout_s: 12
ball:
  position: [2.0, 3.25]
ours:
  - id: 0
    position: [0.0, 1.0]
    heading_deg: 0
    skill: simple_kick
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def test_a_wall_ball_is_pulled_off_the_wall_first_then_shot_into_the_goal(workspace_factory) -> None:
    s = play_session(workspace_factory, SKILLS, PLAY, name="wall")
    skill = s.assigned_skill(0)
    off_wall = skill.skill_set.get_skill("pull_ball_off_wall")
    s.step()
    assert skill.state.value == "off the wall"
    assert off_wall.initialized  # running beneath simple_kick
    # It hands back once the ball is on the dribbler inside the field, and shoots from there.
    step_until(s, lambda: skill.state.value != "off the wall", 8.0)
    assert s.sim.ball().y <= s.system.field.half_width_m
    while s.outcome is None:
        s.step()
    assert s.outcome is Outcome.SUCCESS, s.reason


SLIDING = """
skill: simple_kick
timeout_s: 4
ball:
  position: [2.096, 0.0]
  speed_mps: 0.8
  direction_deg: 90
ours:
  - id: 0
    position: [2.0, 0.0]
    heading_deg: 0
    velocity_mps: [0.0, 0.8]
    skill: simple_kick
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def test_a_kick_taken_while_sliding_sideways_goes_where_it_aims(workspace_factory) -> None:
    # The kicker adds the robot's own velocity to the ball's: a robot that kicks along its
    # heading while still sliding sideways sends the ball off the aim (0.8 m/s across a 6 m/s
    # kick is 7.6 degrees). The skill kicks only when the ball will leave along the aim.
    s = play_session(workspace_factory, SKILLS, SLIDING, name="sliding")
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "kicked", 3.0)
    s.step()
    ball = s.sim.ball()
    aim = math.atan2(skill.aim_y - ball.y, skill.aim_x - ball.x)
    sent = math.atan2(ball.vy, ball.vx)
    assert abs(math.degrees(sent - aim)) <= skill.tolerance_deg() + 0.5
