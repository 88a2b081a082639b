# Edge play: receive_pass: a 4 m/s diagonal pass from deep in our half to a receiver in theirs, which
# starts with its back to the passer.
description: take a 4 m/s diagonal pass from our half up to a receiver in theirs, back to the passer
skill: receive_pass
timeout_s: 6
ball:
  position: [[-2.0, -1.6], [-2.2, -1.8]]
ours:
  - id: 0
    position: [[1.3, 1.7], [0.8, 1.4]]
    heading_deg: [0, 60]
    skill: receive_pass
theirs:
  - id: 0
    position: [[-2.8, -2.6], [-2.6, -2.4]]
    behaviour: kick_to
    target: [[1.3, 1.7], [0.8, 1.4]]
    kick_speed_mps: 4.0
    wait_s: 0.5
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
