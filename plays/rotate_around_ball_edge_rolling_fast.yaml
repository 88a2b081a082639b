# Edge play: rotate_around_ball with a ball rolling at 0.6-0.9 m/s (its limit is 1 m/s).
description: orbit a ball rolling at up to 0.9 m/s to face their goal through it, keeping clear of it
skill: rotate_around_ball
timeout_s: 7
ball:
  position: [[-0.5, 0.5], [-0.5, 0.5]]
  speed_mps: [0.6, 0.9]
  direction_deg: [-180, 180]
ours:
  - id: 0
    position: [[0.8, 1.5], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - always: robot_away_from_ball
    robot: 0
    distance_m: 0.16
  - always: robot_in_field
    robot: 0
