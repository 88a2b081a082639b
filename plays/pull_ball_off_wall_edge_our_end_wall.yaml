# Edge play: pull_ball_off_wall at our own end wall, beside our defense area (not in it).
description: recover a ball against our end wall beside our goal and keep it out of our goal
skill: pull_ball_off_wall
timeout_s: 9
ball:
  position: [[-4.779, -4.7], [1.3, 2.6]]
ours:
  - id: 0
    position: [[-3.0, -1.5], [-2.0, 2.5]]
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
  - always: ball_not_in_goal
    goal: ours
