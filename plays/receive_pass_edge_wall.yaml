# Edge play: receive_pass by the touch line, the pass running along it (inside the field) with
# the wall beside the receiver. The passer stands behind the ball: kick_to's shots leave a few
# degrees off their aim toward the side the kicker turned from, and from below the ball (as this
# play first had it, with targets up to 0.1 m past the line) 47 of 50 passes crossed the touch
# line before the receiver, out of play, where navigation keeps a robot not at the ball.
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
    position: [[1.8, 2.1], [2.6, 2.9]]
    heading_deg: 180
    behaviour: kick_to
    target: [[-2.1, -2.1], [2.85, 2.98]]
    kick_speed_mps: 3.0
    wait_s: 0.3
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
