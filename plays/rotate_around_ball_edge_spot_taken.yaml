# Edge play: rotate_around_ball: an opponent stands 0.35-0.45 m behind the ball, near the spot the orbit ends
# on: the robot must finish facing their goal through the ball without touching ball or opponent.
description: orbit to face their goal through a still ball when an opponent stands 0.35-0.45 m behind it
skill: rotate_around_ball
timeout_s: 7
ball:
  position: [[-0.3, 0.3], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[1.0, 1.5], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
theirs:
  - id: 0
    position: [[-0.85, -0.75], [-0.5, 0.5]]
    behaviour: static
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - always: ball_speed_below
    speed_mps: 0.02
  - always: robot_in_field
    robot: 0
