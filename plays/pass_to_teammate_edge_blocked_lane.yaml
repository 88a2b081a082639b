# Edge play: pass_to_teammate: an opponent stands 0.5-0.7 m off the straight lane to the receiver:
# the pass must still get there (the lane is narrow, not shut).
description: pass 3-4 m to a teammate with an opponent standing half a metre off the straight lane
skill: pass_to_teammate
timeout_s: 8
ball:
  position: [[-1.0, -0.5], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-1.8, -1.4], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[2.0, 2.5], [-0.5, 0.5]]
    heading_deg: [-180, 180]
    skill: receive_pass
    args: {passer_id: 0}
theirs:
  - id: 0
    position: [[0.5, 1.0], [0.5, 0.7]]
    behaviour: static
validations:
  - eventually: robot_has_ball
    robot: 1
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
  - always: robot_in_field
    robot: 1
