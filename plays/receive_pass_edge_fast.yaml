# Edge play: receive_pass with a very fast, accurate pass (5.8 m/s, near the 6.5 m/s limit): the
# ball takes under half a second, so it must be aimed within about 0.15 m of the receiver.
description: take a 5.8 m/s pass on the dribbler without it bouncing off
skill: receive_pass
timeout_s: 5
ball:
  position: [[0.8, 1.2], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.1, -1.9], [-0.05, 0.05]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[1.5, 1.7], [-0.4, 0.4]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.0, -2.0], [-0.08, 0.08]]
    kick_speed_mps: 5.8
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
