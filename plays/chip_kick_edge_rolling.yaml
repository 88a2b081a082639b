# Edge play (issue 13): chip_kick with the ball still rolling (0.4-0.8 m/s, across) when the skill
# starts, a defender blocking 0.6 m in front of it: collect the moving ball, then chip over.
description: collect a rolling ball and chip it over a blocking defender
skill: chip_kick
timeout_s: 9
ball:
  position: [[-0.6, 0.0], [-1.0, -0.4]]
  speed_mps: [0.4, 0.8]
  direction_deg: [60, 120]
ours:
  - id: 0
    position: [[-2.2, -1.4], [-1.5, 1.5]]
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
