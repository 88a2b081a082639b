# Edge play: pull_ball_off_wall with an opponent standing on the straight line to the ball.
description: recover a wall ball with an opponent standing on the straight way to it
skill: pull_ball_off_wall
timeout_s: 10
ball:
  position: [[0.5, 1.5], [-3.279, -3.2]]
ours:
  - id: 0
    position: [[-1.5, -0.5], [0.5, 1.5]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
theirs:
  - id: 0
    position: [[-0.2, 0.3], [-1.6, -1.2]]
    heading_deg: [-180, 180]
    behaviour: static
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
