# Edge play: strip_ball: the holder dribbles along the front of our defense area: the robot must take
# the ball without entering the area.
description: take the ball off a holder dribbling along the front of our defense area
skill: strip_ball
timeout_s: 8
ball:
  position: [[-3.2, -3.1], [-1.6, -1.2]]
ours:
  - id: 0
    position: [[-2.5, -2.0], [0.5, 1.5]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[-3.1, -3.0], [-1.6, -1.2]]
    heading_deg: 90
    behaviour: hold_ball
    path: [[-3.1, 1.5]]
    speed_mps: 0.6
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
  - always: robot_outside_defense_areas
    robot: 0
