# Edge play: pass_to_teammate: the receiver stands 2.5-3.5 m straight behind the passer, which starts at the
# ball facing away from it.
description: pass 2.5-3.5 m back to a teammate straight behind the passer, which starts facing away from it
skill: pass_to_teammate
timeout_s: 8
ball:
  position: [[0.0, 0.5], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-0.35, -0.25], [-0.5, 0.5]]
    heading_deg: [-20, 20]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[-3.0, -2.5], [-0.6, 0.6]]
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
