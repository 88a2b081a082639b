# Skill play: intercept_ball with the ball rolling across the robot's front.
# The ball is rolled from their half toward our left or right side; the robot starts near
# our goal and must meet it and hold it in its mouth.
description: meet a ball rolling across the field and catch it
skill: intercept_ball
timeout_s: 6
ball:
  position: [[1.0, 2.0], [-1.5, 1.5]]
  speed_mps: [1.5, 2.5]
  toward: [[-2.5, -1.5], [-2.5, 2.5]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-1.0, 1.0]]
    heading_deg: 0
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
