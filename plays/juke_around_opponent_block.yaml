# Skill play: juke_around_opponent against a defender that keeps itself between the ball and
# their goal, half a metre from the ball (block), moving at up to 1 m/s. It backs off as the
# ball comes and swings round with it; the robot must get the ball past it to the target just
# outside their defense area.
description: dribble past a defender that keeps between the ball and the goal
skill: juke_around_opponent
timeout_s: 12
ball:
  position: [[-1.0, -0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-2.5, -1.8], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: juke_around_opponent
    args: {target: [2.8, 0.0]}
theirs:
  - id: 0
    position: [[-0.2, 0.3], [-0.3, 0.3]]
    heading_deg: 180
    behaviour: block
    distance_m: 0.5
    speed_mps: 1.0
validations:
  - eventually: ball_near_point
    point: [2.8, 0.0]
    distance_m: 0.2
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
