"""Frustration and adaptation of the four first skills: each is made to fail, and must adapt."""

from __future__ import annotations

import math
from pathlib import Path

from workbench.model.world import BallState, RobotState, Team
from workbench.plays.play import load_play
from workbench.runtime.runner import Session
from workbench.runtime.vision import VisionPreset

REPO = Path(__file__).resolve().parents[2]


def play_session(workspace_factory, skill: str, text: str, **overrides: float) -> Session:
    files = {"plays/t.yaml": text}
    # simple_kick hands wall balls to pull_ball_off_wall, which hands corner balls to pull_ball_off_corner.
    for name in ("move_to_ball", "intercept_ball", "simple_kick", "dribble_point", "pull_ball_off_wall",
                 "pull_ball_off_corner"):
        files[f"skills/{name}.py"] = (REPO / "skills" / f"{name}.py").read_text()
        files[f"params/{name}.yaml"] = (REPO / "params" / f"{name}.yaml").read_text()
    ws = workspace_factory(files)
    play = load_play(ws.play_file("t"))
    return Session(ws, play, seed=1, overrides={skill: overrides} if overrides else None)


def one_robot(skill: str, ball: str, args: str = "") -> str:
    return f"""
skill: {skill}
timeout_s: 30
ball: {ball}
ours:
  - {{id: 0, position: [-2.0, 0.0], heading_deg: 0, skill: {skill}{args}}}
validations:
  - {{eventually: ball_in_goal, goal: ours}}
"""


def test_move_to_ball_frustrated_by_a_ball_that_keeps_leaving_goes_round_wider(workspace_factory) -> None:
    s = play_session(workspace_factory, "move_to_ball", one_robot("move_to_ball", "{position: [0.0, 0.0]}"))
    skill = s.assigned_skill(0)
    for _ in range(20):
        s.step()
    assert skill.last_evaluation is True and skill.extra_clearance_m == 0.0
    # Whenever the robot gets near, the ball is somewhere else: no progress, ever.
    frustrated = False
    for i in range(240):
        r = s.robots[(Team.OURS, 0)]
        s.move_ball(r.x + 0.8 * math.cos(i), r.y + 0.8 * math.sin(i))
        s.step()
        frustrated |= skill.last_evaluation is False
    assert frustrated
    assert skill.extra_clearance_m > 0.0  # update widened its approach
    widened = skill.extra_clearance_m
    # Adapted behaviour: the point it lines up on is further from the ball than the param says.
    s.move_ball(1.0, 1.0)
    s.move_robot((Team.OURS, 0), 1.0, -1.0, 0.0)  # beside the ball: it must go behind first
    s.step()
    d = s.destinations[0]
    behind = math.hypot(d.x - 1.0, d.y - 1.0)
    assert behind > skill.params.behind_distance_m + widened / 2


def test_intercept_ball_frustrated_by_a_miss_leads_earlier(workspace_factory) -> None:
    text = one_robot("intercept_ball", "{position: [1.5, 0.0], speed_mps: 2.0, toward: [-3.0, 0.0]}")
    s = play_session(workspace_factory, "intercept_ball", text)
    skill = s.assigned_skill(0)
    lead = skill.current_lead_time_s()
    for _ in range(15):  # the robot is ahead of the ball, waiting for it
        s.step()
    assert skill.approached and skill.misses == 0
    # The ball goes past it (as if it had slipped by): a miss.
    r = s.robots[(Team.OURS, 0)]
    s.move_ball(r.x - 0.4, r.y + 0.3, -2.0, 0.0)
    frustrated = False
    for _ in range(5):
        s.step()
        frustrated |= skill.last_evaluation is False
    assert frustrated
    assert skill.misses == 1
    assert skill.current_lead_time_s() == lead + skill.params.lead_time_step_s


def test_simple_kick_frustrated_by_a_shot_it_cannot_line_up_accepts_a_rougher_one(workspace_factory) -> None:
    text = one_robot("simple_kick", "{position: [1.0, 0.5]}").replace("goal: ours", "goal: theirs")
    s = play_session(workspace_factory, "simple_kick", text, aim_tolerance_deg=1.0, aim_tolerance_step_deg=3.0)
    skill = s.assigned_skill(0)
    contact = s.system.robot.front_distance_m + s.system.ball.radius_m
    frustrated, nudges = False, 0
    while s.outcome is None:
        s.step()
        frustrated |= skill.last_evaluation is False
        if skill.state.value == "aim" and nudges < 40:
            # A defender keeps knocking it 6 degrees off its aim, ball still in the mouth.
            b = s.ball
            h = math.atan2(skill.aim_y - b.y, skill.aim_x - b.x) + math.radians(6)
            s.move_robot((Team.OURS, 0), b.x - contact * math.cos(h), b.y - contact * math.sin(h), h)
            nudges += 1
    assert frustrated  # held the ball past align_timeout_s without a shot it dared
    assert skill.tolerance_deg() > 1.0  # update loosened the aim...
    assert s.outcome.value == "success"  # ...and it scored


def test_dribble_point_frustrated_by_losing_the_ball_carries_slower(workspace_factory) -> None:
    text = one_robot("dribble_point", "{position: [-1.5, 0.0]}", ", args: {target: [1.5, 0.0]}")
    s = play_session(workspace_factory, "dribble_point", text)
    skill = s.assigned_skill(0)
    for _ in range(600):
        s.step()
        if skill.state.value == "carry" and s.frame_number > 30:
            break
    assert skill.state.value == "carry"
    speed = skill.speed_mps()
    r = s.robots[(Team.OURS, 0)]
    s.move_ball(r.x - 0.5, r.y + 0.5)  # knocked off the dribbler
    frustrated = False
    for _ in range(20):
        s.step()
        frustrated |= skill.last_evaluation is False
    assert frustrated and skill.losses == 1
    assert skill.speed_mps() == max(speed * skill.params.slow_down_frac, skill.params.min_carry_speed_mps)
    assert skill.state.value == "get ball"  # and it goes back for the ball


def test_has_ball_answers_for_the_frame_vision_has_now(workspace_factory) -> None:
    # has_ball is worked out once a vision frame for all of a robot's skills: a new frame, or a
    # reset world, must give a fresh answer.
    s = play_session(workspace_factory, "move_to_ball", one_robot("move_to_ball", "{position: [3.0, 2.0]}"))
    skill = s.assigned_skill(0)
    kick = s.skill_sets[0].get_skill("simple_kick")
    s.step()
    assert not skill.has_ball() and not kick.has_ball()
    touching_m = skill.system.robot.front_distance_m + skill.system.ball.radius_m
    r = s.robots[(Team.OURS, 0)]
    s.move_ball(r.x + math.cos(r.heading) * (touching_m + 0.005), r.y + math.sin(r.heading) * (touching_m + 0.005))
    assert not skill.has_ball()  # vision has not seen the move yet
    s.step()
    assert skill.has_ball() and kick.has_ball() and kick.has_ball(0.01) and not kick.has_ball(0.0)
    s.move_ball(3.0, 2.0)
    s.step()
    assert not skill.has_ball() and not kick.has_ball()
    s.move_ball(r.x + math.cos(r.heading) * (touching_m + 0.005), r.y + math.sin(r.heading) * (touching_m + 0.005))
    s.step()
    assert skill.has_ball()
    s.reset()
    skill = s.assigned_skill(0)
    assert not skill.has_ball()  # the play's ball again, 5 m away


def test_me_is_the_robot_in_the_frame_vision_has_now(workspace_factory) -> None:
    # A skill's ``me`` is its robot's own view, which vision renews with every frame it makes: it
    # must be the robot in the current frame for every skill of every robot (also one that has
    # not run: a teammate's skill reads it), after a step, a move, a reset and a restored world.
    text = """
skill: move_to_ball
timeout_s: 30
ball: {position: [1.0, 0.5]}
ours:
  - {id: 0, position: [-2.0, 0.0], heading_deg: 0, skill: move_to_ball}
  - {id: 3, position: [-1.0, 1.0], heading_deg: 90, skill: intercept_ball}
validations:
  - {eventually: ball_in_goal, goal: ours}
"""

    def check(s: Session) -> None:
        for rid, skill_set in s.skill_sets.items():
            for skill in skill_set.skills.values():
                assert skill.me is s.vision.current.ours[rid]

    for preset in VisionPreset:
        s = play_session(workspace_factory, "move_to_ball", text)
        s.vision_preset = preset
        s.reset()
        check(s)
        for _ in range(5):
            s.step()
            check(s)
        s.move_robot((Team.OURS, 3), 2.0, -1.0, 0.0)
        for _ in range(4):  # realistic vision shows the move a few frames late
            s.step()
            check(s)
        assert abs(s.assigned_skill(3).me.x - 2.0) < 0.1
        s.reset()
        check(s)
        s.restore_world(BallState(0.0, 0.0), [RobotState(Team.OURS, 0, 1.5, 1.5, 0.0)])
        check(s)
        assert abs(s.skill_sets[0].get_skill("simple_kick").me.x - 1.5) < 0.01
