# Edge play: intercept_ball with the ball rolling away from the robot, along the field or
# toward a wall at 1-2 m/s: it must chase, catch up and take the ball before it leaves the field.
description: catch up with a ball rolling away at 1-2 m/s
skill: intercept_ball
timeout_s: 8
ball:
  position: [[-1.5, 0.0], [-1.0, 1.0]]
  speed_mps: [1.0, 2.0]
  direction_deg: [-30, 30]
ours:
  - id: 0
    position: [[-3.5, -2.5], [-1.0, 1.0]]
    heading_deg: 0
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
