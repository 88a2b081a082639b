# Edge play: intercept_ball on the Division A field (12 x 9 m) with a long, fast cross.
description: meet a 3-4 m/s ball crossing the Division A field
skill: intercept_ball
division: A
timeout_s: 7
ball:
  position: [[4.5, 5.5], [3.2, 4.0]]
  speed_mps: [3.0, 4.0]
  direction_deg: [205, 235]
ours:
  - id: 0
    position: [[-3.5, -1.0], [-3.8, -2.0]]
    heading_deg: [-180, 180]
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
