# Edge play: intercept_ball: the ball rolls into the touch-line wall at a steep angle and bounces back: the
# meeting point must follow the bounce and the robot take the ball by the wall (the run-off is
# allowed there, margin 0.3 m like the other wall plays).
description: meet a ball that rolls into the touch-line wall at a steep angle and bounces back
skill: intercept_ball
timeout_s: 7
ball:
  position: [[0.5, 1.5], [1.0, 2.0]]
  speed_mps: [1.5, 2.5]
  direction_deg: [100, 140]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-1.5, 0.0]]
    heading_deg: [-180, 180]
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
