# Skill play: pass_to_teammate over 5-6.5 m. Robot 0 passes from our half to robot 1 waiting
# in their half (receive_pass), across the field; the kick must be hard enough to get there
# and aimed well enough for the receiver to reach the line.
description: pass 5-6.5 m up and across the field to a teammate running receive_pass
skill: pass_to_teammate
timeout_s: 9
ball:
  position: [[-2.5, -2.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-3.3, -2.8], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[2.2, 3.0], [-2.2, 2.2]]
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
