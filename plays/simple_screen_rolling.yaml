# Skill play: simple_screen with the ball rolling. The ball rolls slowly (0.3-0.7 m/s) across
# our half; an opponent 2-3 m away chases it (1.5 m/s). Our robot starts near the ball on
# the far side from the opponent and must stay between the two as both move: where the
# opponent meets the screen keeps changing.
description: keep a chasing opponent off a ball that rolls across the field
skill: simple_screen
timeout_s: 8
ball:
  position: [[-1.5, -1.0], [-1.2, -0.4]]
  speed_mps: [0.3, 0.7]
  direction_deg: [60, 120]
ours:
  - id: 0
    position: [[-2.4, -1.8], [-1.5, 0.0]]
    heading_deg: [-180, 180]
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [[0.8, 1.5], [-1.0, 1.5]]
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
