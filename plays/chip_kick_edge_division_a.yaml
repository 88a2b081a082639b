# Edge play (issue 13): chip_kick on the Division A field, near the longest chip the kicker has
# (6.5 m/s at 45 degrees first lands 4.3 m on): over a blocker 0.6 m in front of the ball onto a
# target 3.6-4.0 m away.
description: Division A, a long chip over a blocker onto a target 3.6-4 m away
skill: chip_kick
division: A
timeout_s: 9
ball:
  position: [[-0.5, -0.1], [-0.6, 0.6]]
ours:
  - id: 0
    position: [[-2.2, -1.4], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [3.5, 0.0]}
theirs:
  - id: 0
    position: [[1.0, 1.5], [-0.5, 0.5]]
    behaviour: block
    distance_m: 0.6
    speed_mps: 1.0
validations:
  - eventually: ball_low_near_point
    point: [3.5, 0.0]
    distance_m: 0.4
    height_m: 0.08
  - always: ball_clear_of_opponents
  - always: robot_in_field
    robot: 0
