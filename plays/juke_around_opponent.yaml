# Skill play: juke_around_opponent against a defender standing still in the way.
# The ball lies a metre or more in front of the robot, a defender stands on (or near) the line
# from the ball to the target 1.2-2 m further on; the robot must take the ball round it and
# bring it to the target on its dribbler.
description: dribble round a defender standing between the ball and the target
skill: juke_around_opponent
timeout_s: 10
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
    position: [[0.2, 0.7], [-0.25, 0.25]]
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
