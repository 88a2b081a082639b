"""chip_kick: it chips over the robot in the way; a chip that comes down wrong frustrates it and it
chips higher; a blocker too close to clear is backed away from first."""

from __future__ import annotations

from helpers import repo_skill_files, step_until

from workbench.plays.play import load_play
from workbench.runtime.runner import Outcome, Session

SKILLS = ("chip_kick", "move_to_ball")

PLAY = """
skill: chip_kick
timeout_s: 8
ball:
  position: [-1.0, 0.0]
ours:
  - id: 0
    position: [-1.6, 0.2]
    heading_deg: 0
    skill: chip_kick
    args: {target: [{TARGET_X}, 0.0]}
theirs:
  - id: 0
    position: [{BLOCKER_X}, 0.0]
    heading_deg: 180
    behaviour: static
validations:
  - {UNTIL}
  - always: robot_in_field
    robot: 0
{ALWAYS}"""

CLEAR = "  - always: ball_clear_of_opponents\n"


FINISHED = "{eventually: skill_finished, robot: 0}"
NEVER = "{eventually: robot_near_point, robot: 0, point: [4.4, 2.9], distance_m: 0.01}"  # run to the timeout


def session(
    workspace_factory, target_x: float = 2.0, blocker_x: float = -0.4, until: str = FINISHED, always: str = CLEAR
) -> Session:
    files = repo_skill_files(*SKILLS)
    play = (
        PLAY.replace("{TARGET_X}", str(target_x))
        .replace("{BLOCKER_X}", str(blocker_x))
        .replace("{UNTIL}", until)
        .replace("{ALWAYS}", always)
    )
    files["plays/chip.yaml"] = play
    ws = workspace_factory(files)
    return Session(ws, load_play(ws.play_file("chip")), seed=1)


def test_it_chips_over_the_blocker_and_comes_down_on_the_target(workspace_factory) -> None:
    s = session(workspace_factory)
    skill = s.assigned_skill(0)
    assert skill.blocker() is not None
    peak, down = 0.0, None
    while s.outcome is None:
        s.step()
        b = s.sim.ball()
        peak = max(peak, b.z)
        if down is None and peak > 0.1 and b.z < 0.05:
            down = (b.x, b.y)  # where it really first came down
    assert s.outcome is Outcome.SUCCESS, s.reason  # finished, never touching the blocker
    assert peak > s.system.robot.height_m and skill.chips == 1
    assert down is not None and abs(down[0] - 2.0) < 0.3 and abs(down[1]) < 0.1


def test_a_chip_that_comes_down_short_frustrates_it_and_it_chips_higher(workspace_factory) -> None:
    # 5.2 m is beyond the longest chip the kicker can make: it comes down far short.
    # (it bounces back off the far wall, perhaps into the blocker: that is not under test here)
    s = session(workspace_factory, target_x=4.2, until=NEVER, always="")
    skill = s.assigned_skill(0)
    margin = skill.margin()
    step_until(s, lambda: skill.last_evaluation is False, 5.0)
    assert skill.state.value == "failed" and skill.failures == 1
    assert skill.margin() == margin + skill.params.height_margin_step_m
    assert not skill.is_finished()
    # Once the ball has come to rest it goes and gets it again.
    step_until(s, lambda: skill.state.value == "get ball", 10.0)


def test_a_blocker_too_close_to_clear_is_backed_away_from_first(workspace_factory) -> None:
    s = session(workspace_factory, blocker_x=-0.78)  # 0.22 m from the ball, centre to centre
    skill = s.assigned_skill(0)
    states = []
    while s.outcome is None:
        s.step()
        if not states or states[-1] != skill.state.value:
            states.append(skill.state.value)
    assert "pull back" in states and states.index("pull back") < states.index("in flight")
    assert s.outcome is Outcome.SUCCESS, s.reason
    assert skill.chips == 1 and skill.failures == 0
