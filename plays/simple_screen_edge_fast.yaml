# Edge play: simple_screen against an opponent that drives at the ball at 2.0 m/s.
description: keep a fast (2.0 m/s) opponent that drives at the ball from reaching it
skill: simple_screen
timeout_s: 8
ball:
  position: [[-1.5, -1.0], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.0, -1.7], [-0.8, 0.8]]
    heading_deg: [-180, 180]
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [[1.5, 2.0], [-1.5, 1.5]]
    behaviour: chase_ball
    speed_mps: 2.0
validations:
  - always: ball_away_from_opponent
    opponent: 0
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - eventually: skill_finished
    robot: 0
    hold_s: 2.0
