# Edge play: acquire_possession: a free ball that an opponent races for from about as far away.
description: get a free ball an opponent races for from about as far away
skill: acquire_possession
timeout_s: 10
ball:
  position: [[-0.5, 0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
theirs:
  - id: 0
    position: [[1.5, 2.5], [-2.0, 2.0]]
    behaviour: chase_ball
    speed_mps: 1.5
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
