# Edge play: turn_and_kick at a ball rolling away from the robot at 0.6-1.0 m/s.
description: catch up with a ball rolling away, turn with it and kick it back through a spot
skill: turn_and_kick
timeout_s: 8
ball:
  position: [[-1.0, -0.5], [-0.5, 0.5]]
  speed_mps: [0.6, 1.0]
  direction_deg: [-20, 20]
ours:
  - id: 0
    position: [[-2.0, -1.6], [-0.5, 0.5]]
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
