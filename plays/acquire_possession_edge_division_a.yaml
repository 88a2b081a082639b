# Edge play (issue 13): acquire_possession on the Division A field: a ball rolling at 1-2.5 m/s
# in any direction, 3-6 m from the robot.
description: Division A, get a moving ball 3-6 m away
skill: acquire_possession
division: A
timeout_s: 10
ball:
  position: [[-1.0, 2.0], [-2.5, 2.5]]
  speed_mps: [1.0, 2.5]
  direction_deg: [-180, 180]
ours:
  - id: 0
    position: [[-5.0, -3.0], [-3.0, 3.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field   # a ball that reaches the wall is pulled off it: the run-off is allowed
    robot: 0
    margin_m: 0.3
