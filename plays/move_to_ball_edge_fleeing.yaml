# Edge play (issue 13): move_to_ball after a slow ball rolling away from the robot. The ball
# was nudged toward their half at 0.6-1.1 m/s (it slides, then rolls on for up to a metre and a
# half); the robot starts 1-2 m behind it and must end with it in the mouth, facing their goal.
description: reach a slow ball rolling away from the robot and face their goal
skill: move_to_ball
timeout_s: 9
ball:
  position: [[-2.0, -1.0], [-1.5, 1.5]]
  speed_mps: [0.6, 1.1]
  direction_deg: [-35, 35]
ours:
  - id: 0
    position: [[-3.8, -3.0], [-1.5, 1.5]]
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
