# Edge play: pull_ball_off_wall on the Division A field, the ball on the far touch-line wall.
description: cross a Division A field to a ball against the far touch-line wall and bring it back
skill: pull_ball_off_wall
division: A
timeout_s: 10
ball:
  position: [[-4.0, 4.0], [-4.779, -4.7]]
ours:
  - id: 0
    position: [[-4.0, 4.0], [-1.0, 2.0]]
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
