# Skill play: acquire_possession with the ball lying against the touch-line wall (the 2002
# aggressor's first case: pull it off the wall). The ball lies in the run-off by the left
# wall, anywhere along it; the robot starts in the field and must end up holding the ball.
description: get a ball lying against the touch-line wall
skill: acquire_possession
timeout_s: 9
ball:
  position: [[-2.5, 2.5], [3.2, 3.279]]
ours:
  - id: 0
    position: [[-3.0, 3.0], [0.0, 2.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - eventually: ball_in_field
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
