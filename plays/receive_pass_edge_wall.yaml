# Edge play: receive_pass by the touch line, the pass running along the wall.
description: take a pass along the touch line with the wall beside the receiver
skill: receive_pass
timeout_s: 6
ball:
  position: [[1.0, 1.5], [2.6, 2.9]]
ours:
  - id: 0
    position: [[-2.3, -1.9], [2.75, 3.0]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[1.8, 2.1], [2.2, 2.5]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.1, -2.1], [2.85, 3.1]]
    kick_speed_mps: 3.0
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
