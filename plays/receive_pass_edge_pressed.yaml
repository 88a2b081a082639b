# Edge play: receive_pass: a 3.5 m/s pass while a second opponent closes on the receiver from the side.
description: take a 3.5 m/s pass with an opponent closing on the receiver
skill: receive_pass
timeout_s: 6
ball:
  position: [[0.8, 1.2], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.2, -1.8], [-0.4, 0.4]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[1.6, 1.8], [-0.6, 0.6]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.0, -2.0], [-0.4, 0.4]]
    kick_speed_mps: 3.5
    wait_s: 0.5
  - id: 1
    position: [[-3.0, -2.6], [1.2, 1.8]]
    behaviour: chase_ball
    speed_mps: 0.8
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
