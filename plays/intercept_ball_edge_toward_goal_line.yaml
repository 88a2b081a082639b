# Edge play: intercept_ball: a 2-3 m/s ball rolls toward our goal line beside the goal; the robot
# starts in front of our goal and must catch it before it leaves the field.
description: catch a 2-3 m/s ball rolling toward our goal line beside the goal, in the field
skill: intercept_ball
timeout_s: 6
ball:
  position: [[-1.0, 0.0], [0.8, 2.0]]
  speed_mps: [2.0, 3.0]
  toward: [-4.5, [1.0, 2.5]]
ours:
  - id: 0
    position: [[-3.8, -3.2], [-0.3, 0.5]]
    heading_deg: [-180, 180]
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
