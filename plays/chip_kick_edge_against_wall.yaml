# Edge play: chip_kick: a ball against the wall is not chip_kick's job (nothing fits behind it on the
# line to the target): it says so and waits clear of the wall.
description: "a ball against the wall is not chip_kick's job: it says so and waits clear of the wall"
skill: chip_kick
timeout_s: 8
ball:
  position: [[-1.0, 1.0], [3.24, 3.27]]
ours:
  - id: 0
    position: [[-2.0, 0.0], [0.5, 2.0]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [2.5, 0.0]}
validations:
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
    margin_m: 0.2
