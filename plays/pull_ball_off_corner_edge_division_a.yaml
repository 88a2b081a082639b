# Edge play: pull_ball_off_corner on the Division A field (12 x 9 m, walls 0.6 m behind the goal lines).
description: recover a ball in a Division A corner, coming from far across the field
skill: pull_ball_off_corner
division: A
timeout_s: 10
ball:
  position: [[6.42, 6.579], [-4.779, -4.62]]
ours:
  - id: 0
    position: [[2.5, 5.0], [-3.0, 1.5]]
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
    margin_m: 0.6
