# Skill play: mark against a cross-field pass. Opponent 1 loiters out on the left of our
# half, drifting along the pass line around (-1.8, 1.5); opponent 0 walks up behind a ball
# on the right wing and, after 1.2 s, hits a hard pass (4 m/s) across to that spot. Our
# robot starts on the far side, near our goal: it has to cross over, take up the mark on
# the line from the ball, and cut the pass out before it reaches opponent 1.
description: take up a mark from the far side and cut out a hard cross-field pass
skill: mark
timeout_s: 9
ball:
  position: [[0.2, 0.6], [-1.4, -1.0]]
ours:
  - id: 0
    position: [[-3.2, -2.6], [-1.5, -0.5]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 0
    position: [[0.85, 1.1], [-2.1, -1.7]]
    behaviour: kick_to
    target: [-1.8, 1.5]
    kick_speed_mps: 4.0
    speed_mps: 0.8
    wait_s: 1.2
  - id: 1
    position: [[-2.2, -1.4], [1.2, 1.8]]
    behaviour: path
    path: [[-1.61, 1.27], [-1.99, 1.73]]
    speed_mps: 0.6
validations:
  - always: ball_away_from_opponent
    opponent: 1
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_speed_below
    speed_mps: 0.4
