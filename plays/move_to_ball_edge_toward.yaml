# Edge play: move_to_ball: the ball rolls at the robot at 1-2 m/s from 2-4 m ahead at an odd angle. The robot
# must meet it where it will be when it gets there (not drive into it and knock it away), take it
# in its mouth and face their goal.
description: reach a ball rolling at the robot at 1-2 m/s from an odd angle and face their goal
skill: move_to_ball
timeout_s: 8
ball:
  position: [[0.5, 1.5], [-2.0, 2.0]]
  speed_mps: [1.0, 2.0]
  toward: [[-2.5, -1.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-1.0, 1.0]]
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
