# Edge play (issue 13): pass_to_teammate with the ball on the touch line (0-12 cm inside it, the
# wall 0.3-0.42 m away) and the receiver inside the field: the passer lines up with its back to
# the wall, closer to the ball than it would in open field, and passes across, into the field.
description: pass from a ball on the touch line, back to the wall, to a teammate in the field
skill: pass_to_teammate
timeout_s: 9
ball:
  position: [[-1.0, 0.0], [2.88, 3.0]]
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
