# Edge play: strip_ball from a holder that dribbles across the field at 1.3 m/s (the seed's
# moving play: 0.8 m/s round a square), coming across the robot's front.
description: take the ball off an opponent that dribbles it across the field at 1.3 m/s
skill: strip_ball
timeout_s: 10
ball:
  position: [[-0.2, 0.2], [1.3, 1.7]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-2.0, -0.5]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[-0.2, 0.2], [1.3, 1.7]]
    behaviour: hold_ball
    path: [[0.0, -2.0], [0.0, 2.0]]
    speed_mps: 1.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
