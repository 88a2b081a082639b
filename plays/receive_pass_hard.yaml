# Skill play: receive_pass with a hard pass: 4.5 m/s from 2.8-3.2 m away, straight at the
# receiver give or take 0.15 m. Arriving at about 3 m/s the ball bounces off a mouth that stands
# still (the dribbler holds a ball meeting it at up to about 2.5 m/s): the receiver must give with it.
description: take a hard 4.5 m/s pass without it bouncing off
skill: receive_pass
timeout_s: 5
ball:
  position: [[0.8, 1.2], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.1, -1.9], [-0.1, 0.1]]
    heading_deg: [-180, 180]
    skill: receive_pass
theirs:
  - id: 0
    position: [[1.5, 1.7], [-0.4, 0.4]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.0, -2.0], [-0.15, 0.15]]
    kick_speed_mps: 4.5
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
