# Edge play (issue 13): acquire_possession with the ball lying in a corner of the run-off, against
# both walls (the 2002 aggressor hands it to the corner skill): the robot must end up holding it,
# back in the field.
description: get a ball lying in a corner, against both walls
skill: acquire_possession
timeout_s: 12
ball:
  position: [[4.62, 4.72], [3.12, 3.22]]
ours:
  - id: 0
    position: [[1.0, 3.0], [-1.5, 1.5]]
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
