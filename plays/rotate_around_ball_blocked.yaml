# Skill play: rotate_around_ball with the short way round blocked.
# The robot stands just off the line between the ball and their goal, on the side of the ball
# where an opponent stands on the orbit. The short way is blocked: the skill must notice it
# makes no progress (evaluate) and go round the other way (update), still never touching the ball.
description: orbit to face their goal through the ball when an opponent blocks the short way round
skill: rotate_around_ball
timeout_s: 8
ball:
  position: [[-0.1, 0.1], [-0.1, 0.1]]
ours:
  - id: 0
    position: [[0.4, 0.7], [0.1, 0.3]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
theirs:
  - id: 0
    position: [[-0.05, 0.05], [0.32, 0.4]]
    heading_deg: -90
    behaviour: static
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - always: ball_speed_below
    speed_mps: 0.02
  - always: robot_in_field
    robot: 0
