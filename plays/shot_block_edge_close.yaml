# Edge play: shot_block against a 4.5 m/s shot from just outside the defense area (1.5-2 m out:
# about 0.4 s to get across).
description: goalie stops a 4.5 m/s shot from 1.5-2 m
skill: shot_block
timeout_s: 7
ball:
  position: [[-3.0, -2.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-1.8, -1.4], [-1.2, 1.2]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 4.5
    speed_mps: 1.5
    wait_s: 0.5
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
