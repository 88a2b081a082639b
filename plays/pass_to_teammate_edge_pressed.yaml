# Edge play: pass_to_teammate: an opponent charges at the ball from the side while the passer gets it.
description: pass 2.5-4 m to a teammate while an opponent charges at the ball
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
theirs:
  - id: 0
    position: [[0.5, 1.0], [-2.8, -2.2]]
    behaviour: chase_ball
    speed_mps: 1.0
validations:
  - eventually: robot_has_ball
    robot: 1
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
  - always: robot_in_field
    robot: 1
