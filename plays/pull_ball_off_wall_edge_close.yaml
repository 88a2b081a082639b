# Edge play: pull_ball_off_wall: the robot starts right beside the wall ball, along the wall and facing
# anywhere: it must get behind the ball from the field side and pull it off.
description: recover a wall ball starting right beside it, along the wall, facing anywhere
skill: pull_ball_off_wall
timeout_s: 8
ball:
  position: [[-1.0, 1.0], [3.2, 3.279]]
ours:
  - id: 0
    position: [[-1.5, 1.5], [2.85, 3.1]]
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
