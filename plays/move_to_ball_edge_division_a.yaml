# Edge play (issue 13): move_to_ball on the Division A field (12 x 9 m). The robot starts deep
# in our half, the ball lies 5-9 m away in their half, anywhere across; it must reach it at full
# speed, brake in time and take it facing their goal.
description: Division A, a still ball 5-9 m away across the field
skill: move_to_ball
division: A
timeout_s: 10
ball:
  position: [[1.0, 3.5], [-3.5, 3.5]]
ours:
  - id: 0
    position: [[-5.0, -3.5], [-3.5, 3.5]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [6.0, 0.0]}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.1
  - eventually: robot_faces_point
    robot: 0
    point: [6.0, 0.0]
    tolerance_deg: 10
  - always: robot_in_field
    robot: 0
