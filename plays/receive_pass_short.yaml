# Skill play: receive_pass with an underhit pass: 1.6-1.8 m/s from about 4 m away. The ball
# slows on the carpet and may stop short of the receiver: it must notice and go and get it,
# rather than wait at its spot for a ball that never arrives.
description: take an underhit pass that may stop short of the receiver
skill: receive_pass
timeout_s: 8
ball:
  position: [[1.0, 1.4], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.8, -2.6], [-0.2, 0.2]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[1.8, 2.0], [-0.6, 0.6]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.7, -2.7], [-0.3, 0.3]]
    kick_speed_mps: 1.7
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
