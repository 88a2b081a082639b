# Skill play: chip_kick over a defender standing half a metre in front of the ball (block: it
# keeps between the ball and their goal). The target lies 2.5-3.5 m on, past the defender; the
# ball must go over it (never touch it) and come down near the target.
description: chip over a defender 0.6 m in front of the ball to come down on a target
skill: chip_kick
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [-0.6, 0.6]]
ours:
  - id: 0
    position: [[-2.0, -1.2], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [3.0, 0.0]}
theirs:
  - id: 0
    position: [[1.2, 1.8], [-0.5, 0.5]]
    behaviour: block
    distance_m: 0.6
    speed_mps: 1.0
validations:
  - eventually: ball_low_near_point
    point: [3.0, 0.0]
    distance_m: 0.4
    height_m: 0.08
  - always: ball_clear_of_opponents
  - always: robot_in_field
    robot: 0
