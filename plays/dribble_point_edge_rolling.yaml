# Edge play (issue 13): dribble_point with a ball still rolling (0.5-0.9 m/s, across the robot's
# way) when the skill starts: it has to collect a moving ball before it can carry it.
description: collect a slowly rolling ball and carry it to a point
skill: dribble_point
timeout_s: 12
ball:
  position: [[-1.5, -0.5], [-1.5, -0.5]]
  speed_mps: [0.5, 0.9]
  direction_deg: [45, 135]
ours:
  - id: 0
    position: [[-3.5, -2.5], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [1.5, 0.0]}
validations:
  - eventually: ball_near_point
    point: [1.5, 0.0]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
