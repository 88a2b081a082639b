"""intercept_ball at the walls: a slow ball resting against a wall is not its job; it says so."""

from __future__ import annotations

import math

from helpers import repo_skill_files, step_until

from workbench.model.world import Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session

PLAY = """\
skill: intercept_ball
timeout_s: 30
ball:
  position: [0.0, 2.8]
  speed_mps: 0.65
  direction_deg: 90
ours:
  - id: 0
    position: [0.0, -1.0]
    heading_deg: 90
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
"""


def test_a_ball_come_to_rest_against_the_wall_is_not_its_job_and_a_free_one_is(workspace_factory) -> None:
    ws = workspace_factory({"plays/wall.yaml": PLAY, **repo_skill_files("intercept_ball", "move_to_ball")})
    session = Session(ws, load_play(ws.play_file("wall")), seed=1)
    skill = session.assigned_skill(0)
    assert skill.is_valid()  # rolling: a ball to meet
    step_until(session, lambda: not skill.is_valid(), seconds=4.0)

    def waiting() -> bool:
        r = session.sim.robot((Team.OURS, 0))
        return math.hypot(r.vx, r.vy) < 0.05 and math.hypot(r.x, r.y - 3.25) < 0.6

    step_until(session, waiting, seconds=5.0)  # beside the ball, still
    for _ in range(60):
        session.step()
    r = session.sim.robot((Team.OURS, 0))
    assert not skill.is_valid() and math.hypot(r.vx, r.vy) < 0.05  # and stays there, not pushing in
    assert session.system.field.wall_y_m - r.y >= session.system.robot.radius_m + 0.01

    # Back in the field, it is its job again, and it takes the ball.
    session.move_ball(0.0, 2.0)
    session.step()
    assert skill.is_valid()
    step_until(session, lambda: skill.is_finished(), seconds=6.0)
