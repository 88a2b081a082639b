# Edge play: receive_pass on the Division A field, a long 4.5 m/s pass over 6-7 m, aimed up to
# 1.2 m to the side of the receiver (within its max_reach_m).
description: take a long Division A pass over 6-7 m
skill: receive_pass
division: A
timeout_s: 6
ball:
  position: [[2.5, 3.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-3.8, -3.4], [-0.6, 0.6]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[3.4, 3.8], [-1.5, 1.5]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-3.6, -3.6], [-0.6, 0.6]]
    kick_speed_mps: 4.5
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
