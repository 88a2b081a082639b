"""cut_goal: frustrated when a shot gets past it or it is kept out of position; it adapts."""

from __future__ import annotations

import math
from pathlib import Path

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[2]

PLAY = """\
skill: cut_goal
timeout_s: 30
ball:
  position: [-1.0, 0.5]
ours:
  - id: 0
    position: [-2.8, 0.0]
    heading_deg: 0
    skill: cut_goal
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def _session(workspace_factory) -> Session:
    files = {
        "plays/defender.yaml": PLAY,
        "skills/cut_goal.py": (REPO / "skills" / "cut_goal.py").read_text(),
        "params/cut_goal.yaml": (REPO / "params" / "cut_goal.yaml").read_text(),
    }
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("defender")), seed=4)


def _steps(session: Session, n: int) -> list[bool | None]:
    out = []
    for _ in range(n):
        session.step()
        out.append(session.assigned_skill(0).last_evaluation)
    return out


def test_a_shot_past_the_defender_frustrates_it_and_it_covers_closer_to_the_ball(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    _steps(session, 120)
    assert skill.state.value == "cover" and skill.is_finished(0.02)
    distance_before = skill.cover_distance_m

    # A shot already beside and behind the defender, on its way to our goal.
    me = session.sim.robot((Team.OURS, 0))
    bx, by = me.x - 0.2, me.y + 0.25
    d = math.hypot(-4.5 - bx, by)
    session.move_ball(bx, by, (-4.5 - bx) / d * 4.0, -by / d * 4.0)
    evaluations = _steps(session, 5)
    assert False in evaluations
    assert skill.shots_past == 1
    assert skill.current_coverage_frac() < skill.params.coverage_frac

    # Back to the same ball: it now stands closer to the ball, hiding more of the goal.
    session.move_ball(-1.0, 0.5)
    _steps(session, 120)
    assert skill.state.value == "cover"
    assert skill.cover_distance_m < distance_before - 0.05


def test_kept_out_of_position_it_gets_frustrated_and_looks_further_ahead(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    patience_frames = round(skill.params.patience_s * 60)
    evaluations = []
    for _ in range(patience_frames + 10):
        session.move_robot((Team.OURS, 0), -2.5, -2.0, 0.0)
        evaluations += _steps(session, 1)
    assert all(evaluations[: patience_frames - 5])
    assert False in evaluations[patience_frames - 5 :]
    assert skill.current_lead_time_s() > skill.params.lead_time_s
    assert skill.current_coverage_frac() == skill.params.coverage_frac
