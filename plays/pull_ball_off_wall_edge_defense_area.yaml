# Edge play outside the skill's job: the ball lies in our defense area, by the end wall beside our
# goal post (the run-off is 0.3 m deep there), where the skill never pulls the ball about; it says so and holds still.
description: a wall ball in our defense area is not the wall skill's; it stops
skill: pull_ball_off_wall
timeout_s: 4
ball:
  position: [[-4.59, -4.52], [0.65, 0.95]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
validations:
  - eventually: skill_not_valid
    robot: 0
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 1.0
  - always: robot_outside_defense_areas
    robot: 0
  - always: robot_in_field
    robot: 0
