# Edge play: intercept_ball: a slow ball (0.6-0.7 m/s) rolls into the touch-line wall and comes to rest
# against it, where nothing gets behind it to collect it: not intercept_ball's job (pull_ball_off_wall's).
# It must say so (is_valid false) and wait clear of the wall beside the ball.
description: "a ball that rolls into the wall and stays there is not intercept_ball's: it says so and waits clear of the wall"
skill: intercept_ball
timeout_s: 6
ball:
  position: [[-0.5, 0.5], [2.75, 2.85]]
  speed_mps: [0.6, 0.7]
  direction_deg: [80, 100]
ours:
  - id: 0
    position: [[-1.5, 1.5], [-1.5, -0.5]]
    heading_deg: [-180, 180]
    skill: intercept_ball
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
