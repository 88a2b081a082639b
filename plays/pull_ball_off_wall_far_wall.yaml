# Skill play: pull_ball_off_wall, ball against the far (right, y = -3.3) touch-line wall.
# The robot starts on the other side of the field, facing anywhere, so it crosses the field
# and arrives at speed; the ball lies anywhere along the wall, touching it or nearly.
description: cross the field to a ball against the far touch-line wall and hold it back in the field
skill: pull_ball_off_wall
timeout_s: 9
ball:
  position: [[-3.5, 3.0], [-3.279, -3.2]]
ours:
  - id: 0
    position: [[-3.0, 3.0], [1.5, 2.8]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - eventually: ball_in_field
    hold_s: 0.3
  - eventually: skill_finished
    robot: 0
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
