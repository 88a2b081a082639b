# Skill play: receive_pass. An opponent robot stands in for the passer (the workbench's kick_to
# behaviour): it lines up behind the ball and passes at 3 m/s toward the receiver's spot, give
# or take half a metre, from 2.8-3.4 m away and from anywhere across 2 m. The receiver waits at
# its spot, facing anywhere; it must get in the ball's path and take the pass on its dribbler
# without it bouncing off.
description: take a 3 m/s pass from about 3 m on the dribbler
skill: receive_pass
timeout_s: 6
ball:
  position: [[0.8, 1.2], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.2, -1.8], [-0.2, 0.2]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[1.6, 1.8], [-0.6, 0.6]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.0, -2.0], [-0.5, 0.5]]
    kick_speed_mps: 3.0
    wait_s: 0.5
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
