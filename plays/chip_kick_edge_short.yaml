# Edge play: chip_kick: a short chip of about 1.5 m over a defender 0.5 m in front of the ball: a low,
# soft chip that must still clear the defender.
description: a short chip of 1.3-1.7 m over a defender 0.5 m in front of the ball
skill: chip_kick
timeout_s: 8
ball:
  position: [[-0.3, 0.3], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.0, -1.2], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [1.5, 0.0]}
theirs:
  - id: 0
    position: [[0.5, 1.0], [-0.3, 0.3]]
    behaviour: block
    distance_m: 0.5
    speed_mps: 1.0
validations:
  - eventually: ball_low_near_point
    point: [1.5, 0.0]
    distance_m: 0.4
    height_m: 0.08
  - always: ball_clear_of_opponents
  - always: robot_in_field
    robot: 0
