# Edge play: mark: the opponent to mark is not on the field: mark says so and stays still.
description: "marking an opponent that is not on the field: mark says so and stays still"
skill: mark
timeout_s: 5
ball:
  position: [[0.1, 0.7], [0.2, 0.9]]
ours:
  - id: 0
    position: [[-1.6, -0.6], [-2.2, -1.4]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 3}
theirs:
  - id: 0
    position: [[1.0, 1.3], [0.8, 1.2]]
    behaviour: static
validations:
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 0.5
