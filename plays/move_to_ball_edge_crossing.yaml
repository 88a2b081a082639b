# Edge play (issue 13): move_to_ball with a slow ball crossing in front of the robot. The ball
# rolls across the field (60-120 degrees, 0.6-1.0 m/s) 1-2 m ahead of the robot; the robot must get
# behind it on the line to their goal and take it in its mouth while it still moves.
description: reach a slow ball crossing in front of the robot and face their goal
skill: move_to_ball
timeout_s: 9
ball:
  position: [[-1.0, 0.5], [-1.8, -0.3]]
  speed_mps: [0.6, 1.0]
  direction_deg: [60, 120]
ours:
  - id: 0
    position: [[-2.8, -2.0], [-1.0, 1.0]]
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
