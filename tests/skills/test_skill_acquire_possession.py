"""acquire_possession: picks the lower-level skill the ball calls for; frustrated, it tries another."""

from __future__ import annotations

import math

from helpers import REPO, play_session

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session
from workbench.workspace import Workspace

SKILLS = ("acquire_possession", "strip_ball", "move_to_ball", "intercept_ball")

PLAY = """
skill: acquire_possession
timeout_s: 10
ball:
  position: [0.0, 0.0]
  speed_mps: {SPEED}
  direction_deg: 180
ours:
  - id: 0
    position: [-2.0, 0.5]
    heading_deg: 0
    skill: acquire_possession
{THEIRS}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
"""

HOLDER = """
theirs:
  - id: 0
    position: [0.3, 0.0]
    heading_deg: 180
    behaviour: hold_ball
"""


def session(workspace_factory, speed: float = 0.0, theirs: str = "") -> Session:
    play = PLAY.replace("{SPEED}", str(speed)).replace("{THEIRS}", theirs)
    return play_session(workspace_factory, SKILLS, play, name="acquire")


def modes_until_success(s: Session) -> list[str]:
    skill, seen = s.assigned_skill(0), []
    while s.outcome is None:
        s.step()
        if not seen or seen[-1] != skill.state.value:
            seen.append(skill.state.value)
    assert s.outcome is Outcome.SUCCESS, s.reason
    return seen


def test_it_approaches_a_still_ball_intercepts_a_fast_one_and_strips_a_held_one(workspace_factory) -> None:
    assert modes_until_success(session(workspace_factory))[:2] == ["approach", "have ball"]
    assert modes_until_success(session(workspace_factory, speed=2.0))[0] == "intercept"
    s = session(workspace_factory, theirs=HOLDER)
    modes = modes_until_success(s)
    assert "strip" in modes and modes[-1] in ("strip", "have ball")
    assert s.sim.possession() == (Team.OURS, 0)


def test_a_ball_that_keeps_getting_away_frustrates_it_and_it_switches_to_intercepting(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    threshold = skill.params.fast_ball_speed_mps
    # Whenever the robot gets near, the ball is put back a metre behind it: the approach stalls.
    for _ in range(int(6.0 / s.frame_dt_s)):
        me, b = s.sim.robot((Team.OURS, 0)), s.sim.ball()
        d = math.hypot(b.x - me.x, b.y - me.y)
        if d < 0.5:
            s.move_ball(me.x - (b.x - me.x) / d, me.y - (b.y - me.y) / d)
        s.step()
        if skill.last_evaluation is False:
            break
    assert skill.last_evaluation is False
    assert skill.state.value == "approach" and skill.switches == 1
    assert skill.fast_threshold() < threshold  # slower balls now count as moving
    s.step()
    # A ball lying still calls for an approach, but for a while it intercepts instead.
    assert s.sim.ball().vx == 0.0 and skill.choose().value == "approach"
    assert skill.state.value == "intercept"
    assert skill.exposed_values()["forced_mode"] == "intercept"
    # Left alone, it gets the ball all the same.
    assert s.run_to_end().outcome is Outcome.SUCCESS


def test_a_still_ball_lying_in_the_run_off_is_fetched() -> None:
    # Division A's 0.6 m behind the goal line: the ball is out there but not against the wall.
    # Clamping the approach to the field lines (as for a ball in play) left the robot on the line.
    ws = Workspace(REPO)
    play = load_play(ws.play_file("acquire_possession_edge_division_a_run_off"))
    for seed in (2, 3, 8):
        session = Session(ws, play, seed=seed)
        assert session.run_to_end().outcome is Outcome.SUCCESS, seed
