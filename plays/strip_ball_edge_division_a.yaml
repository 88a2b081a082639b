# Edge play: strip_ball on the Division A field from a holder 4-6 m away that dribbles off.
description: chase down a Division A holder dribbling away and take the ball off it
skill: strip_ball
division: A
timeout_s: 10
ball:
  position: [[0.0, 1.0], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-5.0, -4.0], [-3.0, 3.0]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[0.0, 1.0], [-1.0, 1.0]]
    behaviour: hold_ball
    path: [[3.0, 2.0], [3.0, -2.0]]
    speed_mps: 0.8
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
