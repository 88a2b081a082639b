# Edge play: pull_ball_off_wall: Division A has 0.6 m of run-off behind the goal lines: a ball against
# their end wall beside the goal (outside the goal-mouth band) must be brought back over the goal line.
description: Division A, recover a ball against their end wall (0.6 m behind the goal line) beside the goal
skill: pull_ball_off_wall
division: A
timeout_s: 10
ball:
  position: [[6.55, 6.579], [1.6, 3.5]]
ours:
  - id: 0
    position: [[3.0, 5.0], [-1.0, 2.0]]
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
    margin_m: 0.6
