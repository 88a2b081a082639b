# Edge play: juke_around_opponent: the robot starts at the ball facing back toward our goal, a defender
# 1-1.7 m on the way to the target: it must turn with the ball and get past.
description: dribble round a defender beside the target line, starting at the ball facing back toward our goal
skill: juke_around_opponent
timeout_s: 10
ball:
  position: [[-0.8, -0.5], [-0.3, 0.3]]
ours:
  - id: 0
    position: [[-0.55, -0.35], [-0.3, 0.3]]
    heading_deg: [150, 210]
    skill: juke_around_opponent
    args: {target: [2.0, 0.0]}
theirs:
  - id: 0
    position: [[0.5, 0.9], [-0.2, 0.2]]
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
