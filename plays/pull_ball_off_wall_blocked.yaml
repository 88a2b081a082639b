# Skill play: pull_ball_off_wall with an opponent standing beside the ball on our side of it,
# where the robot would like to come in from. It must see that side is taken, come in along
# the wall from the other side (from upfield) and pull the ball out without fouling into the
# opponent.
description: recover a ball against the touch-line wall when an opponent blocks the usual side
skill: pull_ball_off_wall
timeout_s: 9
ball:
  position: [[0.8, 1.2], [3.22, 3.279]]
ours:
  - id: 0
    position: [[-2.5, 2.5], [0.5, 2.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
theirs:
  - id: 0
    position: [[0.45, 0.6], [2.95, 3.15]]
    heading_deg: [0, 90]
    behaviour: static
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
