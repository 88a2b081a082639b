# Edge play: turn_and_kick at a ball crossing in front of the robot at 0.8-1.5 m/s.
description: take a ball crossing at 0.8-1.5 m/s, turn with it and kick it through a spot behind
skill: turn_and_kick
timeout_s: 7
ball:
  position: [[-0.5, 0.5], [-1.8, -1.2]]
  speed_mps: [0.8, 1.5]
  direction_deg: [75, 105]
ours:
  - id: 0
    position: [[-2.0, -1.2], [-0.5, 0.5]]
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
