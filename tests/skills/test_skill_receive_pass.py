"""receive_pass: a pass that gets past or bounces off frustrates it; it leads more or gives more."""

from __future__ import annotations

from helpers import play_session, step_until

from workbench.model.world import Team
from workbench.runtime.runner import Session

SKILLS = ("receive_pass", "move_to_ball", "intercept_ball")

PLAY = """
skill: receive_pass
timeout_s: 10
ball:
  position: {BALL}
ours:
  - id: 0
    position: [-2.0, 0.0]
    heading_deg: 0
    skill: receive_pass
    args: {ARGS}
  - id: 1
    position: [1.2, 0.0]
    heading_deg: 180
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
"""


def session(workspace_factory, args: str = "{}", ball: str = "[1.0, 0.0]") -> Session:
    return play_session(workspace_factory, SKILLS, PLAY.replace("{ARGS}", args).replace("{BALL}", ball), name="receive")


def test_a_pass_that_gets_past_frustrates_it_and_it_leads_more(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    for _ in range(10):
        s.step()
    assert skill.state.value == "wait"
    lead = skill.lead_time()
    # A hard pass from close by, well wide: no robot gets across in time.
    s.move_ball(-1.2, 0.7, -4.0, 0.0)
    step_until(s, lambda: skill.last_evaluation is False, 1.5)
    assert skill.misses == 1
    assert skill.lead_time() > lead
    # It does not give up on the ball: it chases it down.
    s.step()
    assert skill.state.value in ("chase", "collect", "hold")


def test_a_pass_that_bounces_off_frustrates_it_and_it_gives_more(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    for _ in range(10):
        s.step()
    give = skill.give()
    # Fired straight at the mouth from 0.3 m at 5 m/s: no time to give with it, it bounces off.
    s.move_ball(-1.6, 0.0, -5.0, 0.0)
    step_until(s, lambda: skill.last_evaluation is False, 1.0)
    assert skill.bounces == 1
    assert skill.give() > give
    # The next, gentler pass it takes.
    step_until(s, lambda: s.sim.possession() == (Team.OURS, 0) and skill.is_finished(), 5.0)


def test_with_a_passer_only_a_ball_that_leaves_the_passer_is_a_pass(workspace_factory) -> None:
    s = session(workspace_factory, args="{passer_id: 1}", ball="[0.0, 1.5]")
    skill = s.assigned_skill(0)
    assert skill.passer_id == 1
    for _ in range(10):
        s.step()
    # A ball rolled at the receiver from elsewhere is not its pass: it keeps its spot.
    s.move_ball(-0.5, 0.0, -3.0, 0.0)
    for _ in range(5):
        s.step()
        assert skill.state.value == "wait"
    # The same ball, played from the passer's feet, is.
    s.move_ball(1.0, 0.0)
    s.step()
    s.move_ball(1.0, 0.0, -3.0, 0.0)
    step_until(s, lambda: skill.state.value in ("get in line", "cushion"), 0.5)
