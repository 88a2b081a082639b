# Edge play: strip_ball from a holder standing by the touch-line wall, facing along it.
description: take the ball off an opponent that holds it beside the touch-line wall
skill: strip_ball
timeout_s: 9
ball:
  position: [[-0.5, 0.5], [2.8, 2.95]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [0.0, 2.0]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[-0.3, 0.3], [2.85, 3.0]]
    heading_deg: [-20, 20]
    behaviour: hold_ball
    speed_mps: 1.0
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
