# Skill play: pass_to_teammate. Robot 0 passes to robot 1, which runs receive_pass.
# The ball lies in front of the passer; the receiver waits 2.5-4 m away, anywhere across a
# wide arc, facing anywhere. The pass must reach it at a speed it can take on its dribbler.
description: pass 2.5-4 m to a teammate running receive_pass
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
    position: [[1.5, 2.5], [-2.0, 2.0]]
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
