# Edge play: simple_screen with the ball by the touch-line wall, the opponent coming along it.
description: screen an opponent off a ball lying near the touch-line wall
skill: simple_screen
timeout_s: 8
ball:
  position: [[-1.2, -0.6], [2.7, 3.0]]
ours:
  - id: 0
    position: [[-2.0, -1.6], [2.2, 2.8]]
    heading_deg: [-180, 180]
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [[1.2, 1.8], [2.0, 3.0]]
    behaviour: chase_ball
    speed_mps: 1.5
validations:
  - always: ball_away_from_opponent
    opponent: 0
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
  - eventually: skill_finished
    robot: 0
    hold_s: 2.0
