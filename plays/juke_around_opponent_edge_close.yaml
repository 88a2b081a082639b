# Edge play (issue 13): juke_around_opponent with the defender standing close, 0.45-0.7 m beyond
# the ball on its line to the target: no room for a run-up fake before it.
description: dribble round a defender standing right in front of the ball
skill: juke_around_opponent
timeout_s: 12
ball:
  position: [[-1.5, -1.0], [-0.4, 0.4]]
ours:
  - id: 0
    position: [[-3.0, -2.2], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: juke_around_opponent
    args: {target: [2.0, 0.0]}
theirs:
  - id: 0
    position: [[-0.7, -0.4], [-0.2, 0.2]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_near_point
    point: [2.0, 0.0]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
