"""shot_block: frustrated when a shot gets past it or it is kept out of position; it adapts."""

from __future__ import annotations

from pathlib import Path

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[2]

PLAY = """\
skill: shot_block
timeout_s: 30
ball:
  position: [-2.5, 0.3]
ours:
  - id: 0
    position: [-4.2, 0.0]
    heading_deg: 0
    skill: shot_block
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def _session(workspace_factory) -> Session:
    files = {"plays/goalie.yaml": PLAY}
    for name in ("shot_block", "dive"):  # shot_block runs dive for fast shots
        files[f"skills/{name}.py"] = (REPO / "skills" / f"{name}.py").read_text()
        files[f"params/{name}.yaml"] = (REPO / "params" / f"{name}.yaml").read_text()
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("goalie")), seed=3)


def _steps(session: Session, n: int) -> list[bool | None]:
    evaluations = []
    for _ in range(n):
        session.step()
        evaluations.append(session.assigned_skill(0).last_evaluation)
    return evaluations


def test_a_shot_past_the_goalie_frustrates_it_and_it_stands_further_out(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    _steps(session, 90)  # settle on the guard point
    assert skill.state.value == "guard" and skill.is_finished(0.02)
    depth_before, guard_x_before = skill.current_depth_m(), skill.target_x

    # A shot that is already behind the goalie, on its way in beside it.
    me = session.sim.robot((Team.OURS, 0))
    session.move_ball(me.x - 0.15, me.y + 0.35, -3.0, 0.0)
    evaluations = _steps(session, 20)
    assert False in evaluations
    assert skill.shots_past == 1
    assert skill.current_depth_m() > depth_before
    assert skill.current_lead_time_s() > skill.params.lead_time_s

    # Same ball position as before: the goalie now guards further from its goal line.
    session.move_ball(-2.5, 0.3)
    _steps(session, 120)
    assert skill.state.value == "guard"
    assert skill.target_x > guard_x_before + 0.02


def test_kept_out_of_position_it_gets_frustrated_and_looks_further_ahead(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    patience_frames = round(skill.params.patience_s * 60)
    evaluations = []
    for _ in range(patience_frames + 10):
        session.move_robot((Team.OURS, 0), -4.35, -0.8, 0.0)  # held away from the guard point
        evaluations += _steps(session, 1)
    assert all(evaluations[: patience_frames - 5])  # patient at first
    assert False in evaluations[patience_frames - 5 :]
    assert skill.current_lead_time_s() > skill.params.lead_time_s
    assert skill.shots_past == 0
