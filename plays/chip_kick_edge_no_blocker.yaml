# Edge play (issue 13): chip_kick with nobody in the way: the chip is sized for the target alone
# (2.5-3.5 m on, off at an angle), and must come down on it.
description: chip onto a target 2.5-3.5 m away, at an angle, with nobody in the way
skill: chip_kick
timeout_s: 8
ball:
  position: [[-0.8, 0.0], [-0.8, 0.4]]
ours:
  - id: 0
    position: [[-2.2, -1.4], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [2.2, 1.4]}
validations:
  - eventually: ball_low_near_point
    point: [2.2, 1.4]
    distance_m: 0.4
    height_m: 0.08
  - always: robot_in_field
    robot: 0
