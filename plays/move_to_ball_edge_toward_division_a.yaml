# Edge play: move_to_ball: Division A, a 1.5-2.5 m/s ball rolls at the robot from 4-6 m: met where it
# will be, not driven into.
description: Division A, reach a 1.5-2.5 m/s ball rolling at the robot from 4-6 m and face their goal
skill: move_to_ball
division: A
timeout_s: 9
ball:
  position: [[1.5, 3.0], [-3.0, 3.0]]
  speed_mps: [1.5, 2.5]
  toward: [[-3.0, -2.0], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-1.0, 1.0]]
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
