# Edge play: chip_kick: the robot starts between the ball and the blocker (on the target side): it
# must go round the ball, then chip over the blocker.
description: chip over a blocker starting on the target side of the ball, between it and the blocker
skill: chip_kick
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [-0.6, 0.6]]
ours:
  - id: 0
    position: [[0.6, 0.8], [-0.6, 0.6]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [3.0, 0.0]}
theirs:
  - id: 0
    position: [[1.6, 2.0], [-0.5, 0.5]]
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
