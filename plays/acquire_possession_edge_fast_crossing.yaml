# Edge play (issue 13): acquire_possession with a fast ball (2-3 m/s) crossing the field in front
# of the robot, 1.5-2.5 m away: it must intercept it (not chase it) and end up holding it.
description: get a fast ball crossing in front of the robot
skill: acquire_possession
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [-2.6, -2.2]]
  speed_mps: [2.0, 3.0]
  direction_deg: [75, 105]
ours:
  - id: 0
    position: [[-2.5, -1.8], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field   # a ball that reaches the wall is pulled off it: the run-off is allowed
    robot: 0
    margin_m: 0.3
