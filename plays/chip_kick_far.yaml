# Skill play: chip_kick over a defender 1.3-1.7 m away that stands still on the way to a target
# 3.5 m on (a far blocker: the chip must still be high when it gets there). The ball lies
# still; the robot starts behind it, facing anywhere.
description: chip over a defender standing 1.3-1.7 m away on the way to the target
skill: chip_kick
timeout_s: 8
ball:
  position: [[-1.0, -0.8], [-0.15, 0.15]]
ours:
  - id: 0
    position: [[-2.5, -1.8], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [2.5, 0.0]}
theirs:
  - id: 0
    position: [[0.5, 0.8], [-0.12, 0.12]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_low_near_point
    point: [2.5, 0.0]
    distance_m: 0.4
    height_m: 0.08
  - always: ball_clear_of_opponents
  - always: robot_in_field
    robot: 0
