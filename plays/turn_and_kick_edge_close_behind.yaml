# Edge play: turn_and_kick: the robot starts right at the ball on the target side, facing anywhere: it
# must get round the ball, take it, turn and kick it through the spot.
description: take a still ball starting right beside it on the target side, turn and kick it through a spot
skill: turn_and_kick
timeout_s: 6
ball:
  position: [[-0.2, 0.2], [-0.3, 0.3]]
ours:
  - id: 0
    position: [[-0.55, -0.4], [-0.3, 0.3]]
    heading_deg: [-180, 180]
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
