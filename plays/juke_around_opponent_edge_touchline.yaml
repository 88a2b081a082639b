# Edge play (issue 13): juke_around_opponent along the touch line: the ball lies 0.3-0.5 m inside
# the line, a defender stands on the way 1.2-1.8 m on, and the target is further along the line.
# The only room is on the field side: the robot must go round that side and stay in the field.
description: dribble round a defender standing in the way along the touch line
skill: juke_around_opponent
timeout_s: 12
ball:
  position: [[-1.5, -1.0], [2.5, 2.7]]
ours:
  - id: 0
    position: [[-3.0, -2.2], [1.0, 2.5]]
    heading_deg: [-180, 180]
    skill: juke_around_opponent
    args: {target: [2.0, 2.6]}
theirs:
  - id: 0
    position: [[0.2, 0.7], [2.45, 2.75]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_near_point
    point: [2.0, 2.6]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
