# Edge play (issue 13): dribble_point to a point 25-35 cm inside their corner (both lines near):
# the robot must brake with the ball in time and stop it on the point without running into the
# walls or losing it.
description: carry the ball into a point near their corner and stop on it
skill: dribble_point
timeout_s: 12
ball:
  position: [[0.5, 2.0], [-1.0, 1.5]]
ours:
  - id: 0
    position: [[-1.5, -0.5], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [4.2, 2.7]}
validations:
  - eventually: ball_near_point
    point: [4.2, 2.7]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
    margin_m: 0.2
