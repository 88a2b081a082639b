# Edge play: shot_block against a 6 m/s shot (the rules allow 6.5) from 2-3.5 m.
description: goalie stops a 6 m/s shot from 2-3.5 m
skill: shot_block
timeout_s: 7
ball:
  position: [[-2.5, -1.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-0.6, -0.2], [-1.5, 1.5]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 6.0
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
