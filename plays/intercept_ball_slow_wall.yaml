# Edge play: intercept_ball with a slow ball (0.4-1 m/s) rolling toward a touch line: it must
# collect it inside the field, by the wall at worst, never drive out after it.
description: collect a slow ball rolling toward the touch line
skill: intercept_ball
timeout_s: 8
ball:
  position: [[-1.0, 1.0], [1.8, 2.3]]
  speed_mps: [0.4, 1.0]
  direction_deg: [60, 120]
ours:
  - id: 0
    position: [[-2.0, 2.0], [-1.5, 0.0]]
    heading_deg: [-180, 180]
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
    margin_m: 0.2
