# Skill play: turn_and_kick, a pass to a spot behind the robot.
# The robot starts between the ball and the spot it must kick to, facing the ball: it takes the
# ball straight on, turns 120-180 degrees with it on the dribbler and kicks it through the spot.
description: take a still ball, turn with it on the dribbler and kick it through a spot behind the robot
skill: turn_and_kick
timeout_s: 6
ball:
  position: [[-0.5, 0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.0, -1.2], [-1.0, 1.0]]
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
