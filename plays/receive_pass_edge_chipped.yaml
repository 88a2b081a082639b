# Edge play: receive_pass: a chipped pass still in the air 2-3 m out (up to 0.5-0.7 m high): the
# receiver waits for it to come down, then takes it after its bounces.
description: take a chipped pass that is still in the air over 2-3 m away, lands and bounces on to the receiver
skill: receive_pass
timeout_s: 7
ball:
  position: [[0.3, 0.8], [-0.4, 0.4]]
  speed_mps: [2.2, 2.8]
  toward: [[-2.0, -2.0], [-0.2, 0.2]]
  height_m: 0.05
  vertical_speed_mps: [1.5, 2.2]
ours:
  - id: 0
    position: [[-2.2, -1.8], [-0.3, 0.3]]
    heading_deg: [-180, 180]
    skill: receive_pass
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
