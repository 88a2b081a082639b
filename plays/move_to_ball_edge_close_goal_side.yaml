# Edge play: move_to_ball: the robot starts 0.2-0.5 m from a still ball, on its goal side and facing
# anywhere: it must go round the ball without touching it, then take it facing their goal.
description: reach a still ball starting right beside it on the goal side, facing anywhere
skill: move_to_ball
timeout_s: 8
ball:
  position: [[0.0, 0.2], [-0.2, 0.2]]
ours:
  - id: 0
    position: [[0.38, 0.5], [-0.25, 0.25]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [4.5, 0.0]}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.1
  - eventually: robot_faces_point
    robot: 0
    point: [4.5, 0.0]
    tolerance_deg: 10
  - always: robot_in_field
    robot: 0
