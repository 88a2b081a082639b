# Edge play (issue 13): move_to_ball with the ball in the run-off near the touch-line wall,
# 14-22 cm from it (centre to wall): room enough for the robot's body between ball line and wall,
# no more. The target lies along the wall, so the line-up point is beside the wall.
description: reach a ball lying near the touch-line wall, facing along the wall
skill: move_to_ball
timeout_s: 9
ball:
  position: [[-1.5, 1.5], [3.08, 3.16]]
ours:
  - id: 0
    position: [[-3.5, -2.5], [0.0, 2.5]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [4.5, 2.8]}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.1
  - eventually: robot_faces_point
    robot: 0
    point: [4.5, 2.8]
    tolerance_deg: 10
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
