# Edge play: strip_ball: the holder stands in their corner with its back to the walls.
description: take the ball off a holder standing in their corner, back to the walls
skill: strip_ball
timeout_s: 9
ball:
  position: [[3.9, 4.1], [2.3, 2.5]]
ours:
  - id: 0
    position: [[1.5, 2.5], [0.0, 1.5]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[4.0, 4.2], [2.5, 2.7]]
    heading_deg: [-150, -120]
    behaviour: hold_ball
    speed_mps: 1.0
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
