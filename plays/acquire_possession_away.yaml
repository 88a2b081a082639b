# Skill play: acquire_possession with the ball rolling away from the robot (the chase case).
# The ball starts a metre or two ahead of the robot and rolls off toward their half at
# 0.8-1.8 m/s; the robot must run it down (it slows as it rolls) and hold it.
description: run down a ball rolling away from the robot
skill: acquire_possession
timeout_s: 7
ball:
  position: [[-2.0, -0.5], [-1.5, 1.5]]
  speed_mps: [0.8, 1.8]
  toward: [[2.0, 3.5], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-3.5, -2.5], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
