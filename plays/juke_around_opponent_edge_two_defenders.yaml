# Edge play: juke_around_opponent: two defenders stand one behind the other on the way to the target: the
# robot must get past both with the ball.
description: dribble past two defenders standing one behind the other on the way to the target
skill: juke_around_opponent
timeout_s: 12
ball:
  position: [[-1.5, -1.0], [-0.3, 0.3]]
ours:
  - id: 0
    position: [[-3.0, -2.2], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: juke_around_opponent
    args: {target: [2.5, 0.0]}
theirs:
  - id: 0
    position: [[0.0, 0.3], [-0.2, 0.2]]
    heading_deg: 180
    behaviour: static
  - id: 1
    position: [[1.2, 1.5], [-0.2, 0.2]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_near_point
    point: [2.5, 0.0]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
