"""mark: frustrated when its opponent keeps getting away from it; it then marks tighter."""

from __future__ import annotations

from pathlib import Path

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[2]

PLAY = """\
skill: mark
timeout_s: 30
ball:
  position: [0.5, 0.5]
ours:
  - id: 0
    position: [-1.0, -1.5]
    heading_deg: 0
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 1
    position: [-2.2, -1.0]
    behaviour: path
    path: [[-2.4, -1.0], [-2.0, -1.0]]
    speed_mps: 0.4
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def _session(workspace_factory) -> Session:
    files = {"plays/marking.yaml": PLAY}
    for name in ("mark", "simple_screen"):  # mark runs simple_screen
        files[f"skills/{name}.py"] = (REPO / "skills" / f"{name}.py").read_text()
        files[f"params/{name}.yaml"] = (REPO / "params" / f"{name}.yaml").read_text()
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("marking")), seed=6)


def test_it_takes_up_the_mark_through_simple_screen(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    for _ in range(150):
        session.step()
    assert skill.state.value == "mark" and skill.is_finished(0.05)
    assert "simple_screen" in session.ran_last_frame[0]
    assert skill.tightenings == 0


def test_an_opponent_that_gets_away_frustrates_it_and_it_marks_tighter(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    screen = session.skill_sets[0].get_skill("simple_screen")
    for _ in range(60):
        session.step()
    assert screen.screen_distance_m() == skill.params.mark_distance_m
    patience_frames = round(skill.params.patience_s * 60)
    evaluations = []
    for i in range(patience_frames + 10):
        # The opponent keeps breaking away: two metres from wherever the marker is.
        me = session.sim.robot((Team.OURS, 0))
        session.move_robot((Team.THEIRS, 1), me.x - 2.0, -1.0 + 0.2 * (i % 2), 0.0)
        session.step()
        evaluations.append(skill.last_evaluation)
    assert all(evaluations[: patience_frames - 5])
    assert False in evaluations[patience_frames - 5 :]
    assert skill.tightenings >= 1
    tighter = skill.current_mark_distance_m()
    assert tighter < skill.params.mark_distance_m
    session.step()
    assert screen.screen_distance_m() == tighter  # simple_screen now runs at the tighter distance
