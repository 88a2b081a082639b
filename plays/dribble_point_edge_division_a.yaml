# Edge play (issue 13): dribble_point on the Division A field: a 5.5-7.5 m carry from our half to
# their penalty mark (2 m in front of their goal line), keeping the ball all the way.
description: Division A, carry the ball 5.5-7.5 m to their penalty mark
skill: dribble_point
division: A
timeout_s: 16
ball:
  position: [[-3.5, -2.0], [-3.0, 3.0]]
ours:
  - id: 0
    position: [[-5.0, -4.0], [-3.0, 3.0]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [4.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [4.0, 0.0]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
