"""mark: frustrated when its opponent keeps getting away from it; it then marks tighter."""

from __future__ import annotations

import math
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


RUNNER_PLAY = """\
skill: mark
timeout_s: 30
ball:
  position: [-0.3, 0.0]
  speed_mps: 3.0
  direction_deg: 180
ours:
  - id: 0
    position: [-1.6, 0.9]
    heading_deg: 0
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 1
    position: [-2.2, 0.9]
    behaviour: path
    path: [[-2.2, -1.5], [-2.2, 1.5]]
    speed_mps: 1.5
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def test_a_pass_to_where_a_running_opponent_will_be_is_blocked(workspace_factory) -> None:
    # The ball rolls along y = 0 toward x = -2.2; the opponent runs down its lane toward that point,
    # 0.9 m off the ball's path now: a pass to where it is going, not to where it is.
    ws = _runner_workspace(workspace_factory, RUNNER_PLAY)
    session = Session(ws, load_play(ws.play_file("runner")), seed=6)
    skill = session.assigned_skill(0)
    states = []
    for _ in range(20):
        session.step()
        states.append(skill.state.value)
    assert "block" in states[5:]
    assert skill.params.pass_lane_m < 0.9  # outside the lane of the opponent's present position


def _runner_workspace(workspace_factory, play: str):
    files = {"plays/runner.yaml": play}
    for name in ("mark", "simple_screen"):
        files[f"skills/{name}.py"] = (REPO / "skills" / f"{name}.py").read_text()
        files[f"params/{name}.yaml"] = (REPO / "params" / f"{name}.yaml").read_text()
    return workspace_factory(files)


# A still ball, the marker and the runner on y = 0, the runner's lane 1.2 m each way.
TURNING_RUNNER_PLAY = (
    RUNNER_PLAY.replace("position: [-0.3, 0.0]\n  speed_mps: 3.0\n  direction_deg: 180\n", "position: [0.5, -2.5]\n")
    .replace("[-1.6, 0.9]", "[-1.6, 0.0]")
    .replace("[-2.2, 0.9]", "[-2.2, 0.0]")
    .replace("[[-2.2, -1.5], [-2.2, 1.5]]", "[[-2.2, -1.2], [-2.2, 1.2]]")
)


def test_a_pass_to_the_lane_of_a_runner_that_is_turning_is_read_at_once(workspace_factory) -> None:
    # The runner turns at the end of its lane (almost standing, 1.2 m off the ball's path, farther
    # than the pass lane): at its pace it is back on the path by the time the ball is.
    ws = _runner_workspace(workspace_factory, TURNING_RUNNER_PLAY)
    session = Session(ws, load_play(ws.play_file("runner")), seed=6)
    skill = session.assigned_skill(0)
    for _ in range(400):
        session.step()
        opp = session.robots[(Team.THEIRS, 1)]
        if opp.y > 1.1 and abs(opp.vy) < 0.2 and session.time_s > 1.0:
            break
    else:
        raise AssertionError("the runner never turned at the end of its lane")
    assert skill.state.value == "mark"
    session.move_ball(-0.3, 0.0, -3.0, 0.0)
    states = []
    for _ in range(6):
        session.step()
        states.append(skill.state.value)
    assert "block" in states


LATE_PLAY = """\
skill: mark
timeout_s: 3
ball:
  position: [1.4, 0.0]
  speed_mps: 3.0
  direction_deg: 180
ours:
  - id: 0
    position: [-1.7, 0.4]
    velocity_mps: [0.0, 1.2]
    heading_deg: 0
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 1
    position: [-2.2, 0.9]
    behaviour: path
    path: [[-2.2, 0.0], [-2.2, 1.0]]
    speed_mps: 1.0
validations:
  - eventually: ball_in_goal
    goal: theirs
"""


def _closest_ball_to_runner(workspace_factory, lunge_m: float) -> float:
    ws = _runner_workspace(workspace_factory, LATE_PLAY)
    session = Session(ws, load_play(ws.play_file("runner")), seed=1, overrides={"mark": {"lunge_m": lunge_m}})
    closest = math.inf
    for _ in range(150):
        session.step()
        ball, opp = session.sim.ball(), session.robots[(Team.THEIRS, 1)]
        closest = min(closest, math.hypot(ball.x - opp.x, ball.y - opp.y))
    return closest


def test_late_for_the_block_it_crosses_the_path_moving_and_keeps_the_ball_from_the_runner(workspace_factory) -> None:
    # The marker runs the wrong way, 0.4 m off the pass's path, as the pass to the runner's lane
    # comes: braking onto the path it arrives after the ball; aiming past it, it gets its body there.
    assert _closest_ball_to_runner(workspace_factory, 0.2) > 0.25
    assert _closest_ball_to_runner(workspace_factory, 0.0) < 0.25
