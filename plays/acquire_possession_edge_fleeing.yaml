# Edge play (issue 13): acquire_possession with a ball running away from the robot (1.2-2 m/s,
# toward their half): it has to catch up with it and take it before it reaches the far end.
description: get a ball rolling away from the robot
skill: acquire_possession
timeout_s: 9
ball:
  position: [[-2.0, -1.0], [-1.5, 1.5]]
  speed_mps: [1.2, 2.0]
  direction_deg: [-25, 25]
ours:
  - id: 0
    position: [[-3.5, -2.8], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field   # a ball that reaches the wall is pulled off it: the run-off is allowed
    robot: 0
    margin_m: 0.3
