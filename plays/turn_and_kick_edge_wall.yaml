# Edge play: turn_and_kick with the ball 0.2-0.35 m from the touch-line wall.
description: take a ball by the touch-line wall, turn with it and kick it to a spot in the field
skill: turn_and_kick
timeout_s: 7
ball:
  position: [[-0.5, 0.5], [2.95, 3.1]]
ours:
  - id: 0
    position: [[-1.5, 1.5], [1.3, 1.8]]
    skill: turn_and_kick
    args: {target: [-2.0, 0.5]}
validations:
  - eventually: ball_near_point
    point: [-2.0, 0.5]
    distance_m: 0.3
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
