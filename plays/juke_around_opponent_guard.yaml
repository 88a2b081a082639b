# Skill play: juke_around_opponent against a defender that slides across to block (guard).
# The defender holds its line 1.5-2 m in front of the ball and slides (at up to 1 m/s) to
# stay between the ball and their goal; the robot must get the ball past it, with a fake or a
# quicker way round, and bring it to the target beyond.
description: dribble past a defender sliding across to stay between the ball and the goal
skill: juke_around_opponent
timeout_s: 12
ball:
  position: [[-1.5, -1.0], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-3.0, -2.2], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: juke_around_opponent
    args: {target: [2.5, 0.0]}
theirs:
  - id: 0
    position: [[0.3, 0.8], [-0.3, 0.3]]
    heading_deg: 180
    behaviour: guard
    speed_mps: 1.0
validations:
  - eventually: ball_near_point
    point: [2.5, 0.0]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
