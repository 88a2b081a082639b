# Edge play: strip_ball: the holder stands facing any way, so the robot may come at its back or side.
description: take the ball off a standing holder facing any way, ours approaching from its back or side
skill: strip_ball
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[-0.3, 0.3], [-1.3, 1.3]]
    heading_deg: [-180, 180]
    behaviour: hold_ball
    speed_mps: 1.0
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
