# Edge play (issue 13): pass_to_teammate to a receiver waiting near their corner (0.3-0.6 m
# inside both lines), 3-4.5 m away: a pass that arrives too hard or wide runs into the walls.
description: pass 3-4.5 m to a teammate waiting near their corner
skill: pass_to_teammate
timeout_s: 9
ball:
  position: [[0.0, 0.5], [0.0, 1.0]]
ours:
  - id: 0
    position: [[-1.0, -0.5], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[3.9, 4.2], [2.4, 2.7]]
    heading_deg: [-180, 180]
    skill: receive_pass
    args: {passer_id: 0}
validations:
  - eventually: robot_has_ball
    robot: 1
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
  - always: robot_in_field
    robot: 1
    margin_m: 0.2
