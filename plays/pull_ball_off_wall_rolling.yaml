# Skill play: pull_ball_off_wall with the ball rolling slowly along the left touch-line wall,
# touching it, at 0.3-0.6 m/s toward our end: into the way the robot comes at it. The robot
# must line up on a moving ball, take it without knocking it on, and hold it back in the field.
description: recover a ball rolling slowly along the touch-line wall
skill: pull_ball_off_wall
timeout_s: 9
ball:
  position: [[-0.5, 1.5], [3.25, 3.279]]
  speed_mps: [0.3, 0.6]
  direction_deg: [175, 185]
ours:
  - id: 0
    position: [[-2.0, 0.5], [1.5, 2.5]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - eventually: ball_in_field
    hold_s: 0.3
  - eventually: skill_finished
    robot: 0
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
