# Edge play: acquire_possession: the ball rolls into their corner and comes to rest against the walls:
# intercept hands over to the corner skill.
description: get a ball rolling into their corner, where it comes to rest against the walls
skill: acquire_possession
timeout_s: 12
ball:
  position: [[2.8, 3.4], [1.6, 2.2]]
  speed_mps: [1.2, 1.8]
  toward: [4.8, 3.3]
ours:
  - id: 0
    position: [[0.0, 1.5], [-1.5, 1.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - eventually: ball_in_field
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
