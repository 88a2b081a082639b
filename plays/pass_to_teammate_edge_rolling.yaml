# Edge play (issue 13): pass_to_teammate with the ball still rolling (0.4-0.8 m/s, across) when
# the skill starts: the passer has to collect it before it can line up the pass (2.5-4 m).
description: collect a rolling ball and pass it 2.5-4 m to a teammate
skill: pass_to_teammate
timeout_s: 9
ball:
  position: [[-1.0, -0.5], [-1.0, -0.5]]
  speed_mps: [0.4, 0.8]
  direction_deg: [60, 120]
ours:
  - id: 0
    position: [[-2.2, -1.6], [-1.0, 1.0]]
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
