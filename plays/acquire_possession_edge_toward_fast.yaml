# Edge play: acquire_possession: a 2.5-4 m/s ball driven at the robot's area, any heading.
description: get a 2.5-4 m/s ball driven at the robot from any angle
skill: acquire_possession
timeout_s: 8
ball:
  position: [[1.0, 2.0], [-2.0, 2.0]]
  speed_mps: [2.5, 4.0]
  toward: [[-2.2, -1.8], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.2, -1.8], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
