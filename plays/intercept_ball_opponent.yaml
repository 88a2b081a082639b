# Edge play: intercept_ball with an opponent standing between the robot and the ball's path.
# The ball crosses in front at 1.5-2.5 m/s; the opponent stands on the robot's straight way to
# the line, so the robot must go around it (navigation) and still be there first.
description: meet a crossing ball with an opponent on the straight way to it
skill: intercept_ball
timeout_s: 6
ball:
  position: [[0.5, 1.5], [2.0, 2.5]]
  speed_mps: [1.5, 2.5]
  direction_deg: [-100, -80]
ours:
  - id: 0
    position: [[-2.5, -2.0], [-0.5, 0.5]]
    heading_deg: 0
    skill: intercept_ball
theirs:
  - id: 0
    position: [[-1.3, -1.0], [-0.3, 0.3]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
