# Skill play: rotate_around_ball round a slowly rolling ball (0.2-0.5 m/s, any direction).
# The robot must follow the ball round to the spot behind it on the line to their goal and
# face the goal through it, keeping clear of it all the way (its centre never within 0.18 m).
description: orbit a slowly rolling ball to face their goal through it, keeping clear of it
skill: rotate_around_ball
timeout_s: 6
ball:
  position: [[-0.5, 0.5], [-0.5, 0.5]]
  speed_mps: [0.2, 0.5]
  direction_deg: [-180, 180]
ours:
  - id: 0
    position: [[0.8, 1.5], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - always: robot_away_from_ball
    robot: 0
    distance_m: 0.18
  - always: robot_in_field
    robot: 0
