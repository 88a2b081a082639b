"""move_to_ball at the walls (issue 13): a ball the robot cannot get behind is not its job.

It says so (``is_valid`` false), waits beside the ball clear of the wall, and takes the ball as
soon as it is free again; a ball near (not against) a wall is lined up closer than in open field.
"""

from __future__ import annotations

import math

from helpers import REPO, repo_skill_files, step_until

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session
from workbench.workspace import Workspace

PLAY = """\
skill: move_to_ball
timeout_s: 30
ball:
  position: [0.0, 3.25]
ours:
  - id: 0
    position: [-1.5, 1.5]
    heading_deg: 0
    skill: move_to_ball
    args: {target: [4.5, 0.0]}
validations:
  - eventually: robot_has_ball
    robot: 0
"""


def _session(workspace_factory) -> Session:
    ws = workspace_factory({"plays/wall.yaml": PLAY, **repo_skill_files("move_to_ball")})
    return Session(ws, load_play(ws.play_file("wall")), seed=3)


def test_a_ball_against_the_wall_is_not_its_job_it_waits_clear_of_the_wall(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    assert not skill.is_valid()
    wall_y = session.system.field.wall_y_m
    for _ in range(4 * 60):
        session.step()
        r = session.sim.robot((Team.OURS, 0))
        assert wall_y - r.y >= session.system.robot.radius_m + 0.01  # never against the wall
    r = session.sim.robot((Team.OURS, 0))
    assert skill.state.value == "wait" and math.hypot(r.vx, r.vy) < 0.05
    assert math.hypot(r.x - 0.0, r.y - 3.25) < skill.params.behind_distance_m + 0.05  # beside the ball
    assert skill.last_evaluation is True  # waiting is not being frustrated

    # The ball is free again (rolled back into the field): it takes it, facing the target.
    session.move_ball(0.0, 2.0)
    step_until(session, lambda: skill.is_finished(), seconds=6.0)
    assert skill.is_valid()


def test_a_ball_near_the_wall_is_lined_up_closer_than_in_open_field(workspace_factory) -> None:
    session = _session(workspace_factory)
    skill = session.assigned_skill(0)
    session.move_ball(0.0, 3.10)  # 0.2 m from the wall: room for the body, not for the line-up
    session.step()
    assert skill.is_valid()
    # Behind the ball, facing (4.5, 0) from there, points at the wall: less room than behind_distance_m.
    ball = session.vision.current.ball
    h = math.atan2(0.0 - ball.y, 4.5 - ball.x)
    room = skill.room_behind(ball.x, ball.y, math.cos(h), math.sin(h))
    assert room < skill.params.behind_distance_m
    step_until(session, lambda: skill.is_finished(), seconds=8.0)  # (lining up 0.3 m back it never got there)


def _toward_outcomes(max_lookahead_s: float | None) -> list[str]:
    """plays/move_to_ball_edge_toward (a ball rolling at the robot at 1-2 m/s) on seeds where
    aiming a fixed 0.15 s ahead of the ball drove the robot into it."""
    ws = Workspace(REPO)
    play = load_play(ws.play_file("move_to_ball_edge_toward"))
    overrides = {} if max_lookahead_s is None else {"move_to_ball": {"max_lookahead_s": max_lookahead_s}}
    outcomes = []
    for seed in (2, 3, 18, 23):
        session = Session(ws, play, seed=seed, overrides=overrides)
        outcomes.append(session.run_to_end().outcome.value)
    return outcomes


def test_a_ball_rolling_at_the_robot_is_met_where_it_will_be_not_knocked_away() -> None:
    # Aiming where the ball will be once the robot gets there, it takes every one of them ...
    assert _toward_outcomes(None) == ["success"] * 4
    # ... where a fixed short look-ahead (the old way) knocks the ball off and chases it out.
    assert _toward_outcomes(0.0).count("success") <= 1
