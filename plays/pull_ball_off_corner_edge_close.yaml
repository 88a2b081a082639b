# Edge play: pull_ball_off_corner: the robot starts 0.5-1 m from a ball in their lower corner, facing anywhere.
description: recover a ball in their lower corner starting close to it, facing anywhere
skill: pull_ball_off_corner
timeout_s: 8
ball:
  position: [[4.62, 4.779], [-3.279, -3.12]]
ours:
  - id: 0
    position: [[3.9, 4.3], [-2.9, -2.4]]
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
