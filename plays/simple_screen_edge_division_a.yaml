# Edge play: simple_screen on the Division A field, the chaser starting 3-4.5 m from the ball.
description: get between a Division A chaser and the ball and keep it off
skill: simple_screen
division: A
timeout_s: 8
ball:
  position: [[-1.5, -1.0], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-2.8, -2.2], [-2.5, 2.5]]
    heading_deg: [-180, 180]
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [[2.0, 3.0], [-3.0, 3.0]]
    behaviour: chase_ball
    speed_mps: 1.5
validations:
  - always: ball_away_from_opponent
    opponent: 0
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - eventually: skill_finished
    robot: 0
    hold_s: 2.0
