# Edge play: pass_to_teammate: a very short pass of 0.6-0.9 m to a teammate beside the ball: soft enough to
# stay on its dribbler.
description: a very short pass of 0.6-0.9 m to a teammate beside the ball
skill: pass_to_teammate
timeout_s: 8
ball:
  position: [[-0.2, 0.2], [-0.2, 0.2]]
ours:
  - id: 0
    position: [[-1.2, -0.8], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[0.4, 0.6], [0.5, 0.7]]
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
