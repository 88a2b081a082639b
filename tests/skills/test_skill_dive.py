"""dive: frustrated when its line point is out of reach; it switches to cutting the ball's path."""

from __future__ import annotations

import math
from pathlib import Path

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

REPO = Path(__file__).resolve().parents[2]
LINE_X = -3.9  # the goalie's line: where it stands when the dive starts

PLAY = """\
skill: dive
timeout_s: 30
ball:
  position: [-1.0, 0.0]
ours:
  - id: 0
    position: [-3.9, 0.0]
    heading_deg: 0
    skill: dive
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def _session(workspace_factory) -> Session:
    files = {
        "plays/dive_test.yaml": PLAY,
        "skills/dive.py": (REPO / "skills" / "dive.py").read_text(),
        "params/dive.yaml": (REPO / "params" / "dive.yaml").read_text(),
    }
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("dive_test")), seed=2)


def _shoot(session: Session, robot_y: float, ball: tuple[float, float], at: tuple[float, float], speed: float) -> None:
    session.move_robot((Team.OURS, 0), LINE_X, robot_y, 0.0)
    d = math.hypot(at[0] - ball[0], at[1] - ball[1])
    session.move_ball(*ball, (at[0] - ball[0]) / d * speed, (at[1] - ball[1]) / d * speed)


def test_an_unreachable_line_point_frustrates_it_and_it_cuts_the_path_instead(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    for _ in range(30):
        session.step()
    assert skill.state.value == "ready" and skill.technique.value == "line"

    # A hard shot from the side: along its line, the goalie cannot get there in time.
    _shoot(session, 0.3, (-3.0, -1.6), (-4.5, -0.3), 6.0)
    session.step()
    assert skill.state.value == "dive"
    assert skill.last_evaluation is False  # the line point is out of reach
    assert skill.technique.value == "path" and skill.technique_switches == 1
    line_point, line_slack_s = (skill.block_x, skill.block_y), skill.slack_s
    assert line_point[0] == LINE_X
    session.step()
    # The path technique goes for another point on the ball's path, with more time to spare.
    assert math.hypot(skill.block_x - line_point[0], skill.block_y - line_point[1]) > 0.2
    assert skill.slack_s > line_slack_s + 0.05

    # The technique stays switched for the next shot.
    for _ in range(90):
        session.step()
    skill.uninitialize()
    _shoot(session, 0.0, (-2.0, 0.0), (-4.5, 0.2), 4.0)
    for _ in range(3):
        session.step()
    assert skill.state.value == "dive" and skill.technique.value == "path"


def test_it_is_finished_once_the_shot_is_blocked(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    for _ in range(30):
        session.step()
    _shoot(session, 0.0, (-2.5, 0.0), (-4.5, 0.15), 4.0)
    for _ in range(120):
        session.step()
        if skill.is_finished():
            break
    assert skill.is_finished()
    assert session.sim.goal_scored() is None
    assert skill.technique.value == "line"  # an easy shot: no reason to change technique
