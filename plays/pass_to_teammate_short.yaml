# Skill play: pass_to_teammate over 1.2-2 m. A short pass is easily too hard: the receiver has
# little time to get in line and cushion it. Robot 1 (receive_pass) waits close by, to the
# side or behind the passer, facing anywhere.
description: short pass of 1.2-2 m to a teammate beside or behind the passer
skill: pass_to_teammate
timeout_s: 7
ball:
  position: [[-0.3, 0.3], [-0.3, 0.3]]
ours:
  - id: 0
    position: [[-0.9, 0.9], [-0.9, -0.6]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[-1.6, 1.6], [1.2, 1.8]]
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
