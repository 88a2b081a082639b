# Skill play: pull_ball_off_corner, ball in the corner of the walls at their left corner
# (x = +4.8, y = +3.3): touching both walls or nearly. The robot starts in their half; it must
# take the ball and hold it back inside the field lines (0.3 m and more from both walls).
description: recover a ball lying in a corner of the walls and hold it back in the field
skill: pull_ball_off_corner
timeout_s: 8
ball:
  position: [[4.62, 4.779], [3.12, 3.279]]
ours:
  - id: 0
    position: [[1.0, 3.5], [-2.5, 2.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_corner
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
