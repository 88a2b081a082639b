# Edge play: intercept_ball: a 3-4.5 m/s ball is driven at the robot's area (up to a metre or so off it), the
# robot facing any way: it must get on the line and catch it, or at least not run away from it.
description: catch a 3-4.5 m/s ball driven straight at the robot, which starts facing any way
skill: intercept_ball
timeout_s: 5
ball:
  position: [[1.5, 2.5], [-1.5, 1.5]]
  speed_mps: [3.0, 4.5]
  toward: [[-2.2, -1.8], [-0.8, 0.8]]
ours:
  - id: 0
    position: [[-2.2, -1.8], [-0.8, 0.8]]
    heading_deg: [-180, 180]
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
