# Edge play: rotate_around_ball: the target is our own goal (a back pass line): the robot starts on our
# side of the ball and must orbit to the far side, never touching the ball.
description: orbit a still ball to face our own goal through it, starting on our side of it
skill: rotate_around_ball
timeout_s: 6
ball:
  position: [[-1.0, 1.0], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
    args: {target: [-4.5, 0.0]}
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - eventually: robot_faces_point
    robot: 0
    point: [-4.5, 0.0]
    tolerance_deg: 5
  - always: ball_speed_below
    speed_mps: 0.02
  - always: robot_in_field
    robot: 0
