# Edge play: pull_ball_off_corner starting in the run-off, against the touch-line wall, between
# the corner and the field: the robot must get out to the diagonal without shoving the ball.
description: recover a corner ball starting in the run-off along the wall next to it
skill: pull_ball_off_corner
timeout_s: 9
ball:
  position: [[4.62, 4.779], [3.12, 3.279]]
ours:
  - id: 0
    position: [[3.4, 4.2], [3.1, 3.2]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_corner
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
