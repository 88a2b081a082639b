# Skill play: simple_screen. The ball lies still in our half; an opponent 1.8-3.3 m away on
# the far side drives straight at it (1.5 m/s). Our robot starts on the near side, behind
# the ball as the opponent sees it: it must go round the ball without touching it, get
# between the two before the opponent arrives, and then keep it off the ball, however it
# pushes and slides, for two seconds.
description: keep an opponent that drives at the ball from reaching it
skill: simple_screen
timeout_s: 8
ball:
  position: [[-1.5, -1.0], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.3, -1.7], [-1.2, 1.2]]
    heading_deg: [-180, 180]
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [[0.8, 1.5], [-1.5, 1.5]]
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
