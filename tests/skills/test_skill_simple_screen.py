"""simple_screen: frustrated when it is kept from screening; it then leads the opponent more."""

from __future__ import annotations

from pathlib import Path

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[2]

PLAY = """\
skill: simple_screen
timeout_s: 30
ball:
  position: [-1.0, 0.0]
ours:
  - id: 0
    position: [-1.8, 1.0]
    heading_deg: 0
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [0.5, -1.0]
    behaviour: path
    path: [[0.5, 1.0], [0.5, -1.0]]
    speed_mps: 1.0
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def _session(workspace_factory) -> Session:
    files = {
        "plays/screen.yaml": PLAY,
        "skills/simple_screen.py": (REPO / "skills" / "simple_screen.py").read_text(),
        "params/simple_screen.yaml": (REPO / "params" / "simple_screen.yaml").read_text(),
    }
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("screen")), seed=5)


def test_it_screens_a_moving_opponent_from_the_ball(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    for _ in range(150):
        session.step()
    assert skill.state.value == "screen" and skill.is_finished()
    assert skill.frustrations == 0


def test_kept_from_screening_it_gets_frustrated_and_leads_the_opponent_more(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    patience_frames = round(skill.params.patience_s * 60)
    evaluations = []
    for _ in range(patience_frames + 10):
        session.move_robot((Team.OURS, 0), -1.8, -2.5, 0.0)  # held off the line, the opponent moving away
        session.step()
        evaluations.append(skill.last_evaluation)
    assert all(evaluations[: patience_frames - 5])
    assert False in evaluations[patience_frames - 5 :]
    assert skill.frustrations >= 1
    assert skill.current_lead_time_s() > skill.params.lead_time_s

    # Against the moving opponent the screen point is now further along its way.
    session.step()
    adapted = skill.screen_point()
    skill.lead_time_s, lead = None, skill.lead_time_s
    plain = skill.screen_point()
    skill.lead_time_s = lead
    opponent_vy = session.vision.current.theirs[0].vy
    assert abs(opponent_vy) > 0.5
    assert (adapted[1] - plain[1]) * opponent_vy > 0.0
