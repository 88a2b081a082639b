# Edge play outside the skill's job: the ball lies against the touch-line wall, so the spot
# behind it on the line from their goal is beyond the wall. rotate_around_ball says it is not
# valid and holds still, clear of the ball, instead of pressing into the wall.
description: the spot behind a wall ball is beyond the wall; the orbit skill says so and stops
skill: rotate_around_ball
timeout_s: 4
ball:
  position: [[-2.0, 2.5], [3.15, 3.279]]
ours:
  - id: 0
    position: [[-1.5, 2.5], [1.5, 2.5]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
validations:
  - eventually: skill_not_valid
    robot: 0
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 1.0
  - always: ball_speed_below
    speed_mps: 0.02
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
