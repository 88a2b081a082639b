# Edge play: rotate_around_ball: the robot starts 0.2-0.6 m from a still ball on its goal side: it must orbit
# half-way round without touching the ball.
description: orbit a still ball starting just beside it on the goal side, never touching it
skill: rotate_around_ball
timeout_s: 6
ball:
  position: [[-0.2, 0.2], [-0.2, 0.2]]
ours:
  - id: 0
    position: [[0.38, 0.45], [-0.25, 0.25]]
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
