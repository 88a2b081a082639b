# Edge play: move_to_ball: a ball at rest in their corner, against both walls, cannot be got behind on the
# line to their goal: not move_to_ball's job (pull_ball_off_corner's). It says so and stops near the
# ball, clear of the walls.
description: "a ball at rest in a corner is not move_to_ball's job: it says so and stops clear of the walls"
skill: move_to_ball
timeout_s: 8
ball:
  position: [[4.7, 4.77], [-3.27, -3.2]]
ours:
  - id: 0
    position: [[1.5, 3.5], [-2.0, 2.0]]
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
