# Edge play (issue 13): pass_to_teammate with the ball near the touch-line wall (15-25 cm from
# it, in the run-off) and the receiver inside the field: the passer lines up with its back near
# the wall, and passes across, into the field.
description: pass from a ball near the touch-line wall to a teammate in the field
skill: pass_to_teammate
timeout_s: 9
ball:
  position: [[-1.0, 0.0], [3.05, 3.15]]
ours:
  - id: 0
    position: [[-2.0, -1.0], [1.0, 2.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[0.0, 1.5], [-0.5, 0.5]]
    heading_deg: [-180, 180]
    skill: receive_pass
    args: {passer_id: 0}
validations:
  - eventually: robot_has_ball
    robot: 1
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
  - always: robot_in_field
    robot: 1
