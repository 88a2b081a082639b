"""pull_ball_off_corner: losing the ball while pulling it out frustrates it; it switches technique."""

from __future__ import annotations

import pytest
from helpers import play_session, step_until

from workbench.model.world import Team
from workbench.runtime.runner import Session

SKILLS = ("pull_ball_off_corner",)

PLAY = """
skill: pull_ball_off_corner
timeout_s: 12
ball:
  position: [4.77, 3.27]
ours:
  - id: 0
    position: [3.5, 2.0]
    heading_deg: 45
    skill: pull_ball_off_corner
validations:
  - eventually: skill_finished
    robot: 0
"""


def session(workspace_factory) -> Session:
    return play_session(workspace_factory, SKILLS, PLAY, name="corner")


def test_a_lost_pull_switches_to_the_spin_technique_which_then_gets_it_out(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "pull", 5.0)
    assert skill.technique.value == "straight"
    pull = skill.pull_speed()
    step_until(s, lambda: min(skill.gap_x_m, skill.gap_y_m) > 0.15, 2.0)
    # Halfway out, the ball is knocked off the dribbler, back into the corner.
    s.move_ball(4.77, 3.27)
    step_until(s, lambda: skill.last_evaluation is False, 0.5)
    assert skill.losses == 1
    assert skill.technique.value == "spin"
    assert skill.pull_speed() < pull
    # The spin technique is what runs now: it turns with the ball before backing out.
    step_until(s, lambda: skill.state.value == "pull", 5.0)
    h0 = skill.me.heading
    for _ in range(20):
        s.step()
    assert abs(skill.me.heading - h0) > 0.4  # the straight pull keeps facing the corner until clear
    step_until(s, lambda: skill.is_finished(), 6.0)
    assert s.sim.possession() == (Team.OURS, 0)


def test_no_progress_switches_technique(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "pull", 5.0)
    # Something holds the robot in the corner: no progress for patience_s.
    r = s.sim.robot((Team.OURS, 0))
    pinned = (r.x, r.y, r.heading)
    for _ in range(int((skill.params.patience_s + 1.0) / s.frame_dt_s)):
        s.move_robot((Team.OURS, 0), *pinned)
        s.step()
        if skill.last_evaluation is False:
            break
    assert skill.last_evaluation is False
    assert skill.technique.value == "spin"


CORNER_A = """
skill: pull_ball_off_corner
division: A
timeout_s: 12
ball:
  position: BALL
ours:
  - id: 0
    position: [4.5, -0.4]
    heading_deg: -110
    skill: pull_ball_off_corner
validations:
  - eventually: skill_finished
    robot: 0
"""


@pytest.mark.parametrize("ball", ["[6.45, -4.7]", "[6.47, -4.72]"])
def test_in_a_division_a_corner_it_lines_up_in_the_deep_run_off_and_pulls_the_ball_out(
    workspace_factory, ball: str
) -> None:
    # 0.45 m behind the goal line (Division A's run-off there is 0.6 m): the line-up spot on the
    # diagonal lies in the run-off, where navigation lets only a target within 0.35 m of the ball
    # go (a line-up spot 0.35 m out sat at the field line's clamp, depending on rounding).
    s = play_session(workspace_factory, SKILLS, CORNER_A.replace("BALL", ball), name="corner_a")
    skill = s.assigned_skill(0)
    f = s.system.field
    assert s.sim.ball().x - f.half_length_m > 0.4
    step_until(s, lambda: skill.state.value == "go in", 5.0)
    step_until(s, lambda: skill.is_finished(), 6.0)
    assert s.sim.possession() == (Team.OURS, 0)
    assert s.sim.ball().x <= f.half_length_m
