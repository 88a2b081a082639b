# Edge play: dribble_point: the target is 0.15 m inside the touch line: the robot must carry the ball
# there and stop on it without losing it to the wall.
description: carry the ball to a point 0.15 m inside the touch line and stop on it
skill: dribble_point
timeout_s: 10
ball:
  position: [[-1.5, -0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [1.0, 2.85]}
validations:
  - eventually: ball_near_point
    point: [1.0, 2.85]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
