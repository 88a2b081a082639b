# Skill play: receive_pass with a wayward pass. The stand-in passer aims 0.6-1.1 m to the
# receiver's left, from 3.5-4 m away at 3.5 m/s: the receiver must run across (and back along
# the ball's path when the run across is too long) to get in its path and take it.
description: take a 3.5 m/s pass aimed up to a metre to the side of the receiver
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
    target: [[-2.35, -2.35], [0.6, 1.1]]
    kick_speed_mps: 3.5
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
