# Edge play outside the skill's job: the ball runs along the touch-line wall at 1-2 m/s, far
# above ball_speed_threshold_mps (that ball is intercept_ball's). pull_ball_off_wall says it is
# not valid and holds still instead of chasing it along the wall.
description: a fast ball along the wall is not the wall skill's; it stops
skill: pull_ball_off_wall
timeout_s: 4
ball:
  position: [[-1.5, 0.0], [3.2, 3.279]]
  speed_mps: [1.0, 2.0]
  direction_deg: [-2, 2]
ours:
  - id: 0
    position: [[-2.0, 1.0], [1.0, 2.2]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
validations:
  - eventually: skill_not_valid
    robot: 0
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 1.0
  - always: robot_in_field
    robot: 0
