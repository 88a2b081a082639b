# Edge play outside the skill's job: the ball lies on the touch-line wall a metre from the corner,
# so pull_ball_off_corner is not valid; it says so and holds still rather than going for it.
description: a wall ball a metre from the corner is not the corner skill's; it stops
skill: pull_ball_off_corner
timeout_s: 4
ball:
  position: [[2.5, 3.6], [3.12, 3.279]]
ours:
  - id: 0
    position: [[0.5, 2.0], [0.0, 2.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_corner
validations:
  - eventually: skill_not_valid
    robot: 0
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 1.0
  - always: robot_away_from_ball
    robot: 0
    distance_m: 0.5
  - always: robot_in_field
    robot: 0
