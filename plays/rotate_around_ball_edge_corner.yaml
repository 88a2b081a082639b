# Edge play: rotate_around_ball: the ball lies 0.45 m from both walls of our corner and the robot starts
# on its goal side: the spot behind the ball is toward the corner, in the run-off, and the robot
# must orbit into it past the walls, never touching the ball.
description: orbit a ball 0.45 m from both walls of our corner, starting on its goal side
skill: rotate_around_ball
timeout_s: 7
ball:
  position: [[-4.35, -4.25], [2.8, 2.9]]
ours:
  - id: 0
    position: [[-4.0, -3.85], [2.3, 2.6]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - eventually: robot_faces_point
    robot: 0
    point: [4.5, 0.0]
    tolerance_deg: 5
  - always: ball_speed_below
    speed_mps: 0.02
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
