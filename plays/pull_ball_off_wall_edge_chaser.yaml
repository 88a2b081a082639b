# Edge play: pull_ball_off_wall: an opponent drives at the wall ball while the robot comes for it.
description: recover a wall ball while an opponent drives at it
skill: pull_ball_off_wall
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [-3.279, -3.2]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-2.5, -1.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
theirs:
  - id: 0
    position: [[1.8, 2.5], [-2.5, -1.5]]
    behaviour: chase_ball
    speed_mps: 0.8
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
