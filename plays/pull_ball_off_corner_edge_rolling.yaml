# Edge play: pull_ball_off_corner with the ball still rolling slowly into the corner.
description: recover a ball that is still rolling into the corner and bouncing off its walls
skill: pull_ball_off_corner
timeout_s: 9
ball:
  position: [[4.5, 4.62], [2.98, 3.1]]
  speed_mps: [0.15, 0.35]
  toward: [4.8, 3.3]
ours:
  - id: 0
    position: [[1.5, 3.5], [-2.0, 2.0]]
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
