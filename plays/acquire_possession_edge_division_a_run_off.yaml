# Edge play: acquire_possession: Division A has 0.6 m of run-off behind the goal lines. A ball lying
# still there, 0.25-0.45 m from the end wall and away from the goal (not against the wall, so not
# the wall skill's), must be fetched like any other: the robot goes into the run-off after it.
description: Division A, get a ball lying in the deep run-off behind their goal line, away from the goal
skill: acquire_possession
division: A
timeout_s: 12
ball:
  position: [[6.15, 6.35], [1.8, 3.5]]
ours:
  - id: 0
    position: [[2.0, 4.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
    margin_m: 0.6
