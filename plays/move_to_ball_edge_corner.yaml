# Edge play (issue 13): move_to_ball with the ball near a corner of their half (30-50 cm from
# both lines) and the target at the centre: the line-up point lies deep in the corner, between
# the ball and both walls.
description: reach a ball near their corner and face the centre of the field
skill: move_to_ball
timeout_s: 9
ball:
  position: [[4.0, 4.2], [2.5, 2.7]]
ours:
  - id: 0
    position: [[1.0, 2.5], [-1.0, 2.0]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [0.0, 0.0]}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.1
  - eventually: robot_faces_point
    robot: 0
    point: [0.0, 0.0]
    tolerance_deg: 10
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
