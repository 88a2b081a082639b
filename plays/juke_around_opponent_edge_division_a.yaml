# Edge play (issue 13): juke_around_opponent on the Division A field, against a defender sliding
# across (guard, 1 m/s) 2-3 m in front of the ball, the target 5-6 m on.
description: Division A, dribble past a sliding defender to a target 5-6 m on
skill: juke_around_opponent
division: A
timeout_s: 14
ball:
  position: [[-2.0, -1.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-4.0, -3.0], [-2.5, 2.5]]
    heading_deg: [-180, 180]
    skill: juke_around_opponent
    args: {target: [4.0, 0.0]}
theirs:
  - id: 0
    position: [[0.5, 1.5], [-0.4, 0.4]]
    heading_deg: 180
    behaviour: guard
    speed_mps: 1.0
validations:
  - eventually: ball_near_point
    point: [4.0, 0.0]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
