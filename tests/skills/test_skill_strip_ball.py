"""strip_ball: an attack the holder survives frustrates it; it comes in from the other side, wider."""

from __future__ import annotations

from helpers import play_session, step_until

from workbench.model.world import Team
from workbench.runtime.runner import Outcome, Session

SKILLS = ("strip_ball", "move_to_ball", "intercept_ball")

# An opponent standing still with the ball on its dribbler, facing +x; our robot behind it.
PLAY = """
skill: strip_ball
timeout_s: 8
ball:
  position: [0.2, 0.0]
ours:
  - id: 0
    position: [-1.5, 0.8]
    heading_deg: 0
    skill: strip_ball
theirs:
  - id: 0
    position: [0.0, 0.0]
    heading_deg: 0
    behaviour: hold_ball
params:
  strip_ball: {PARAMS}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: {HOLD}
"""


def session(workspace_factory, params: str = "{}", hold_s: float = 0.5) -> Session:
    play = PLAY.replace("{PARAMS}", params).replace("{HOLD}", str(hold_s))
    return play_session(workspace_factory, SKILLS, play, name="strip")


def test_it_takes_the_ball_off_a_standing_holder(workspace_factory) -> None:
    s = session(workspace_factory, hold_s=3.0)
    skill = s.assigned_skill(0)
    step_until(s, lambda: s.sim.possession() == (Team.THEIRS, 0), 1.0)
    assert skill.is_valid()
    # It gets the ball into its own mouth and carries it clear of the holder's: done.
    step_until(s, skill.is_finished, 5.0)
    assert s.sim.possession() == (Team.OURS, 0)
    assert skill.failed_attacks == 0


def test_an_attack_the_holder_survives_frustrates_it_and_it_comes_in_wider_from_the_other_side(
    workspace_factory,
) -> None:
    # Nearly head-on (15 degrees) the ball stays wedged in the holder's mouth: that attack fails.
    s = session(workspace_factory, "{approach_angle_deg: 15.0, mouth_offset_m: 0.0}")
    skill = s.assigned_skill(0)
    step_until(s, lambda: skill.state.value == "attack", 3.0)
    side, angle = skill.side, skill.angle_deg()
    step_until(s, lambda: skill.last_evaluation is False, 2.0)
    assert s.sim.possession() != (Team.OURS, 0)  # the holder kept it
    assert skill.failed_attacks == 1
    assert skill.side is not side
    assert skill.angle_deg() == angle + skill.params.approach_angle_step_deg
    assert skill.state.value == "approach"  # lining up again, for the new way in
    # From there, the wider attack from the other side takes the ball.
    assert s.run_to_end().outcome is Outcome.SUCCESS
    assert skill.failed_attacks == 1


LOOSE_PLAY = """
skill: strip_ball
timeout_s: 8
ball:
  position: [0.0, 0.0]
ours:
  - id: 0
    position: [-1.5, 0.8]
    heading_deg: 0
    skill: strip_ball
theirs:
  - id: 0
    position: [1.5, 0.0]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: robot_has_ball
    robot: 0
"""


def test_a_loose_ball_nobody_held_is_not_its_job_and_it_holds_still(workspace_factory) -> None:
    s = play_session(workspace_factory, SKILLS, LOOSE_PLAY, name="loose")
    skill = s.assigned_skill(0)
    start = s.sim.robot((Team.OURS, 0))
    for _ in range(60):
        s.step()
        assert not skill.is_valid()
    r = s.sim.robot((Team.OURS, 0))
    assert abs(r.x - start.x) < 0.02 and abs(r.y - start.y) < 0.02, "it did not go for a ball nobody holds"
    assert skill.is_finished() is False
