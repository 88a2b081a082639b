# Skill play: pull_ball_off_wall, ball against the left touch-line wall (y = +3.3), anywhere along it.
# The ball lies in the run-off, touching the wall or nearly; the robot starts in the field. It
# must take the ball and hold it back inside the field lines (0.3 m and more from the wall).
description: recover a ball lying against the near touch-line wall and hold it back in the field
skill: pull_ball_off_wall
timeout_s: 8
ball:
  position: [[-3.0, 3.5], [3.2, 3.279]]
ours:
  - id: 0
    position: [[-2.5, 2.5], [1.0, 2.5]]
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
