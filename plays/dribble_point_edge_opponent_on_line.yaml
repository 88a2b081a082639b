# Edge play (issue 13): dribble_point with an opponent standing still on the straight line from
# the ball to the target, 1-2 m beyond the ball. Carrying straight on runs the ball into it: the
# robot must take the ball round the opponent and still stop with it on the point.
description: carry the ball to a point past an opponent standing on the straight line
skill: dribble_point
timeout_s: 12
ball:
  position: [[-2.0, -1.5], [-0.3, 0.3]]
ours:
  - id: 0
    position: [[-3.5, -2.8], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [1.5, 0.0]}
theirs:
  - id: 0
    position: [[-0.3, 0.5], [-0.1, 0.1]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_near_point
    point: [1.5, 0.0]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
