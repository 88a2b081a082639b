# Edge play outside the skill's job: the ball lies loose, more than 0.5 m from every opponent,
# so there is nothing to strip. strip_ball says it is not valid and holds still.
description: a loose ball nobody holds is not the strip skill's; it stops
skill: strip_ball
timeout_s: 4
ball:
  position: [[-0.5, 0.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[1.5, 2.0], [-1.0, 1.0]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: skill_not_valid
    robot: 0
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 1.0
  - always: robot_away_from_ball
    robot: 0
    distance_m: 0.5
  - always: robot_in_field
    robot: 0
