# Edge play: rotate_around_ball with the ball 0.4-0.55 m from the touch-line wall, the robot
# starting on the wall side: the orbit's way round by the wall is too tight, so it goes round
# the field side.
description: orbit a ball near the touch-line wall, starting between the ball and the wall
skill: rotate_around_ball
timeout_s: 7
ball:
  position: [[0.5, 2.0], [2.75, 2.9]]
ours:
  - id: 0
    position: [[2.3, 2.8], [2.9, 3.15]]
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
