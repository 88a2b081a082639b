# Edge play: receive_pass with a pass that crosses 1.1-1.4 m to the side of the receiver.
description: take a 3 m/s pass that crosses well to the side of the receiver
skill: receive_pass
timeout_s: 6
ball:
  position: [[1.3, 1.7], [-0.6, 0.6]]
ours:
  - id: 0
    position: [[-2.5, -2.2], [-0.1, 0.1]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[2.1, 2.3], [-0.8, 0.4]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.35, -2.35], [-1.4, -1.1]]
    kick_speed_mps: 3.0
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
