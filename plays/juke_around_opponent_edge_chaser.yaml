# Edge play (issue 13): juke_around_opponent against a defender that comes straight at the ball
# (chase_ball, 0.8 m/s) from 1.5-2 m beyond it: the robot must take the ball and get it past the
# defender as it arrives, then on to the target.
description: dribble past a defender charging at the ball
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
    position: [[0.3, 0.8], [-0.3, 0.3]]
    heading_deg: 180
    behaviour: chase_ball
    speed_mps: 0.8
validations:
  - eventually: ball_near_point
    point: [2.0, 0.0]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
