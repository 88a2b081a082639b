# Skill play: strip_ball against an opponent standing still with the ball on its dribbler.
# The opponent (hold_ball) takes the ball lying next to it, facing whichever way it came in;
# our robot starts 2 m or more away and must take the ball off it and keep it.
description: take the ball off a standing opponent that holds it on its dribbler
skill: strip_ball
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[-0.3, 0.3], [-1.3, 1.3]]
    behaviour: hold_ball
    speed_mps: 1.0
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
