# Skill play: dribble_point carries the ball to the penalty mark of their goal.
# The ball lies still somewhere on our half; the robot must bring it to (1.5, 0) and hold it.
description: carry a ball on the dribbler to a point and stop on it
skill: dribble_point
timeout_s: 10
ball:
  position: [[-2.0, -0.5], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-3.5, -2.5], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [1.5, 0.0]}
validations:
  - eventually: ball_near_point
    point: [1.5, 0.0]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
