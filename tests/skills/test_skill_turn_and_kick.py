"""turn_and_kick: frustrated by a ball dropped while turning or a kick that goes wide; adapts."""

from __future__ import annotations

import math

from helpers import play_session, step_until

from workbench.runtime.runner import Outcome, Session

SKILLS = ("turn_and_kick", "move_to_ball", "intercept_ball", "pull_ball_off_wall", "pull_ball_off_corner")

PLAY = """
skill: turn_and_kick
timeout_s: 10
ball:
  position: [0.0, 0.0]
ours:
  - id: 0
    position: [-0.6, 0.0]
    heading_deg: 0
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.25
"""


def session(workspace_factory) -> Session:
    return play_session(workspace_factory, SKILLS, PLAY, name="turn")


def test_a_ball_dropped_while_turning_frustrates_it_and_it_turns_slower(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "turn" and abs(skill.me.omega) > 1.0, 4.0)
    speed = skill.turn_speed()
    # The ball is knocked out of the mouth mid-turn.
    s.move_ball(0.6, 0.6)
    step_until(s, lambda: skill.last_evaluation is False, 1.0)
    assert skill.drops == 1
    assert skill.turn_speed() < speed
    assert skill.state.value == "get ball"  # and it goes to take the ball again


def test_a_kick_that_goes_wide_tightens_the_aim_and_slows_the_turn(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "kicked", 5.0)
    tolerance, speed = skill.tolerance_deg(), skill.turn_speed()
    # The kick is deflected 30 degrees off its line (as by a robot in the way).
    b = s.sim.ball()
    v = math.hypot(b.vx, b.vy)
    heading = math.atan2(b.vy, b.vx) + math.radians(30)
    s.move_ball(b.x, b.y, v * math.cos(heading), v * math.sin(heading))
    step_until(s, lambda: skill.last_evaluation is False, 1.0)
    assert skill.wide_kicks == 1
    assert skill.tolerance_deg() < tolerance
    assert skill.turn_speed() < speed
    assert skill.kick_error_deg is not None and skill.kick_error_deg > skill.params.miss_angle_deg


WALL = """
skill: turn_and_kick
timeout_s: 10
ball:
  position: [0.0, 3.25]
ours:
  - id: 0
    position: [-1.5, 2.0]
    heading_deg: 0
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.3
"""


def test_a_wall_ball_is_pulled_off_the_wall_first_then_turned_and_kicked(workspace_factory) -> None:
    # Collected straight on, a ball against the wall would need the robot behind it, in the wall:
    # move_to_ball says it does not fit and waits. The wall skill brings it back first.
    s = play_session(workspace_factory, SKILLS, WALL, name="wall")
    skill = s.assigned_skill(0)
    s.step()
    assert skill.state.value == "off the wall"
    assert skill.skill_set.get_skill("pull_ball_off_wall").initialized
    step_until(s, lambda: skill.state.value == "turn", 6.0)
    assert s.sim.ball().y <= s.system.field.half_width_m  # back in the field, on the dribbler
    while s.outcome is None:
        s.step()
    assert s.outcome is Outcome.SUCCESS, s.reason
