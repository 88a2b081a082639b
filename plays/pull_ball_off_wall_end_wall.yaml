# Skill play: pull_ball_off_wall, ball against the end wall behind their goal line (x = +4.8),
# left of the goal (not behind it, not in the corner). The robot starts in their half; it comes at the
# ball from the corner side and pulls it out facing the middle, in front of their goal.
description: recover a ball against the end wall beside their goal and hold it back in the field
skill: pull_ball_off_wall
timeout_s: 8
ball:
  position: [[4.7, 4.779], [0.8, 2.6]]
ours:
  - id: 0
    position: [[1.5, 3.5], [-2.5, 2.5]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
theirs:
  - id: 0
    position: [4.3, 0.0]
    heading_deg: 180
    behaviour: goalie
    speed_mps: 1.0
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
