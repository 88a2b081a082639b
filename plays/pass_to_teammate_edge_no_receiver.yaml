# Edge play: pass_to_teammate: the receiver is not on the field: pass_to_teammate says so and stays still.
description: "passing to a teammate that is not on the field: pass_to_teammate says so and stays still"
skill: pass_to_teammate
timeout_s: 5
ball:
  position: [[-1.0, -0.5], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-1.8, -1.4], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 4}
validations:
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 0.5
