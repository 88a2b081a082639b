# Edge play: pull_ball_off_corner with an opponent standing on the straight way to the corner.
description: recover a corner ball with an opponent standing on the straight line to it
skill: pull_ball_off_corner
timeout_s: 10
ball:
  position: [[4.62, 4.779], [-3.279, -3.12]]
ours:
  - id: 0
    position: [[1.0, 2.0], [-1.0, 0.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_corner
theirs:
  - id: 0
    position: [[3.1, 3.3], [-2.3, -2.0]]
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
