# Edge play: juke_around_opponent: no defender stands on the way (the only opponent is off to the side):
# nothing to juke, and the skill just carries the ball to the target.
description: with no defender on the way the juke just carries the ball to the target
skill: juke_around_opponent
timeout_s: 6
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
    position: [[1.0, 2.0], [2.2, 2.8]]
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
