"""rotate_around_ball: it gets frustrated when it cannot get round, and then turns round."""

from __future__ import annotations

import math

from helpers import play_session, step_until

from workbench.model.world import Team
from workbench.runtime.runner import Session

SKILLS = ("rotate_around_ball",)

PLAY = """
skill: rotate_around_ball
timeout_s: 10
ball:
  position: [0.0, 0.0]
ours:
  - id: 0
    position: [0.3, 0.1]
    heading_deg: 180
    skill: rotate_around_ball
validations:
  - eventually: skill_finished
    robot: 0
"""


def session(workspace_factory) -> Session:
    return play_session(workspace_factory, SKILLS, PLAY, name="rotate")


def test_held_in_place_it_gets_frustrated_and_goes_the_other_way(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    key = (Team.OURS, 0)
    for _ in range(20):  # let it pick its way round and get on the circle
        s.step()
    direction = skill.direction
    assert direction != 0 and skill.switches == 0
    # Something holds the robot where it is: no progress round the ball.
    r = s.sim.robot(key)
    pinned = (r.x, r.y, r.heading)
    frustrated_at = None
    for _ in range(int(3.0 / s.frame_dt_s)):
        s.move_robot(key, *pinned)
        s.step()
        if skill.last_evaluation is False:
            frustrated_at = s.time_s
            break
    assert frustrated_at is not None, "no progress for patience_s must frustrate it"
    # update adapted: it now goes round the other way...
    assert skill.switches == 1
    assert skill.direction == -direction
    # ...and, let go, it gets there that way (the ball never touched).
    for _ in range(int(4.0 / s.frame_dt_s)):
        s.step()
        if skill.is_finished():
            break
    assert skill.is_finished()
    b = s.sim.ball()
    assert math.hypot(b.vx, b.vy) < 1e-6


def test_touching_the_ball_frustrates_it_and_it_orbits_wider(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    s.step()
    radius = skill.radius_m()
    # Put the ball right against the robot: touching it is the technique failing.
    r = s.sim.robot((Team.OURS, 0))
    s.move_ball(r.x - 0.115, r.y)
    s.step()
    assert skill.last_evaluation is False
    assert skill.radius_m() > radius


WALL_PLAY = """
skill: rotate_around_ball
timeout_s: 10
ball:
  position: [0.0, 2.0]
ours:
  - id: 0
    position: [0.6, 1.5]
    heading_deg: 180
    skill: rotate_around_ball
validations:
  - eventually: skill_finished
    robot: 0
"""


def test_with_the_spot_behind_the_ball_beyond_a_wall_it_says_so_and_holds_still(workspace_factory) -> None:
    s = play_session(workspace_factory, SKILLS, WALL_PLAY, name="wall")
    skill = s.assigned_skill(0)
    key = (Team.OURS, 0)
    for _ in range(15):  # on its way round
        s.step()
    assert skill.is_valid()
    # The ball is put against the touch-line wall: the spot behind it (from their goal) is beyond the wall.
    s.move_ball(0.0, s.system.field.wall_y_m - 0.03)
    s.step()
    assert not skill.is_valid()
    for _ in range(60):
        s.step()
    r = s.sim.robot(key)
    assert math.hypot(r.vx, r.vy) < 0.05, "it stops instead of pressing on toward the wall"
    assert s.sim.ball().y > s.system.field.wall_y_m - 0.05, "and leaves the ball where it is"
    # Back in the open, it is its job again and it gets round.
    s.move_ball(0.0, 2.0)
    step_until(s, lambda: skill.is_finished(), 6.0)
