# Skill play: rotate_around_ball. A still ball; the robot starts on the far side of it, between
# the ball and their goal, facing anywhere. It must orbit round to the spot behind the ball and
# face their goal through it without ever touching the ball (a touched ball moves).
description: orbit a still ball from its far side to face their goal through it, never touching it
skill: rotate_around_ball
timeout_s: 6
ball:
  position: [[-1.0, 1.0], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[1.5, 2.5], [-2.0, 2.0]]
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
