# Skill play: acquire_possession with a ball rolling across the field (the intercept case).
# The ball is rolled at 1-2.2 m/s from their half toward our side lines at random angles; the
# robot starts near our goal and must get it and hold it.
description: get a ball rolling across or toward the robot
skill: acquire_possession
timeout_s: 6
ball:
  position: [[0.5, 2.5], [-2.0, 2.0]]
  speed_mps: [1.0, 2.2]
  toward: [[-3.0, -1.5], [-2.5, 2.5]]
ours:
  - id: 0
    position: [[-3.5, -2.0], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
