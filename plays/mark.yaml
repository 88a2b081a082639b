# Skill play: mark. Opponent 1 loiters in our half, drifting back and forth around
# (-2.2, -1.0); opponent 0 walks up behind a ball about 3 m away and, after 1.5 s, passes it
# (3 m/s) to that spot. Our robot starts off to the side and must shadow opponent 1 on the
# line from the ball, then cut out the pass: the ball must never come within 0.25 m of
# opponent 1, and must end up stopped.
description: shadow an opponent and cut out the pass to it
skill: mark
timeout_s: 9
ball:
  position: [[0.1, 0.7], [0.2, 0.9]]
ours:
  - id: 0
    position: [[-1.6, -0.6], [-2.2, -1.4]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 0
    position: [[1.0, 1.3], [0.8, 1.2]]
    behaviour: kick_to
    target: [-2.2, -1.0]
    kick_speed_mps: 3.0
    speed_mps: 0.8
    wait_s: 1.5
  - id: 1
    position: [[-2.5, -1.9], [-1.4, -0.6]]
    behaviour: path
    path: [[-2.45, -1.0], [-1.95, -1.0]]
    speed_mps: 0.4
validations:
  - always: ball_away_from_opponent
    opponent: 1
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_speed_below
    speed_mps: 0.4
