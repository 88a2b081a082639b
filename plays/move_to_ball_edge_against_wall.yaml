# Edge play (issue 13): the ball lies 3-6 cm from the touch-line wall (centre to wall): the
# robot's body cannot get behind it on any line into the field, so this is not move_to_ball's
# job (pull_ball_off_wall's). The skill must say so (is_valid false) and stop clear of the wall
# beside the ball, instead of pushing into the wall for the whole timeout.
description: "a ball against the wall is not move_to_ball's job: it says so and stops clear of the wall"
skill: move_to_ball
timeout_s: 8
ball:
  position: [[-2.0, 2.0], [3.24, 3.27]]
ours:
  - id: 0
    position: [[-3.5, 3.5], [0.0, 2.0]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [4.5, 0.0]}
validations:
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 0.5
  - eventually: robot_near_ball
    robot: 0
    distance_m: 0.6
  - always: robot_in_field
    robot: 0
    margin_m: 0.2
