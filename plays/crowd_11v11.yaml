# Crowd play: 11 v 11 on Division A (22 robots). Every robot is one of ours, each running a skill that goes
# for the same ball (the bench_sim crowd): robots crowd the ball as in a game. For 60 s no
# robot may leave the field by more than 0.1 m, but for one in the crowd at the ball (within
# 1 m of it), which may be pressed into the run-off up to the wall; one that is out there has
# 1 s to come back in (a ball that goes leaves robots out there). No skill may raise.
# Navigation keeps them off each other and inside the field.
description: 22 robots, every one running a skill, 60 s on Division A
skill: move_to_ball
division: A
timeout_s: 61
ball:
  position: [[-1.0, 1.0], [-1.0, 1.0]]
  speed_mps: [0.5, 2.5]
  direction_deg: [-180, 180]
ours:
  - {id: 0, position: [-5.40, -3.90], heading_deg: [-180, 180], skill: move_to_ball, args: {target: [4.5, 0.0]}}
  - {id: 1, position: [-3.24, -3.90], heading_deg: [-180, 180], skill: intercept_ball}
  - {id: 2, position: [-1.08, -3.90], heading_deg: [-180, 180], skill: simple_kick}
  - {id: 3, position: [1.08, -3.90], heading_deg: [-180, 180], skill: dribble_point, args: {target: [1.5, 0.5]}}
  - {id: 4, position: [3.24, -3.90], heading_deg: [-180, 180], skill: acquire_possession}
  - {id: 5, position: [5.40, -3.90], heading_deg: [-180, 180], skill: receive_pass}
  - {id: 6, position: [-5.40, -1.30], heading_deg: [-180, 180], skill: turn_and_kick}
  - {id: 7, position: [-3.24, -1.30], heading_deg: [-180, 180], skill: rotate_around_ball}
  - {id: 8, position: [-1.08, -1.30], heading_deg: [-180, 180], skill: move_to_ball}
  - {id: 9, position: [1.08, -1.30], heading_deg: [-180, 180], skill: intercept_ball}
  - {id: 10, position: [3.24, -1.30], heading_deg: [-180, 180], skill: acquire_possession, args: {target: [-2.0, 1.0]}}
  - {id: 11, position: [5.40, -1.30], heading_deg: [-180, 180], skill: move_to_ball, args: {target: [4.5, 0.0]}}
  - {id: 12, position: [-5.40, 1.30], heading_deg: [-180, 180], skill: intercept_ball}
  - {id: 13, position: [-3.24, 1.30], heading_deg: [-180, 180], skill: simple_kick}
  - {id: 14, position: [-1.08, 1.30], heading_deg: [-180, 180], skill: dribble_point, args: {target: [1.5, 0.5]}}
  - {id: 15, position: [1.08, 1.30], heading_deg: [-180, 180], skill: acquire_possession}
  - {id: 16, position: [3.24, 1.30], heading_deg: [-180, 180], skill: receive_pass}
  - {id: 17, position: [5.40, 1.30], heading_deg: [-180, 180], skill: turn_and_kick}
  - {id: 18, position: [-5.40, 3.90], heading_deg: [-180, 180], skill: rotate_around_ball}
  - {id: 19, position: [-3.24, 3.90], heading_deg: [-180, 180], skill: move_to_ball}
  - {id: 20, position: [-1.08, 3.90], heading_deg: [-180, 180], skill: intercept_ball}
  - {id: 21, position: [1.08, 3.90], heading_deg: [-180, 180], skill: acquire_possession, args: {target: [-2.0, 1.0]}}
validations:
  - always: robots_in_field
    margin_m: 0.1
    ball_zone_m: 1.0
    grace_s: 1.0
  - always: no_skill_error
  - eventually: no_skill_error
    hold_s: 60
