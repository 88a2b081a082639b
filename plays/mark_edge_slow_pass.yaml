# Edge play (issue 13): mark against a soft pass (1.8 m/s over 2.5-3 m, still rolling when it
# reaches the marked opponent): slower than the passes the marker usually reads, and it must still
# be cut out before it reaches opponent 1.
description: shadow an opponent and cut out a soft pass to it
skill: mark
timeout_s: 10
ball:
  position: [[0.1, 0.5], [0.2, 0.9]]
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
    kick_speed_mps: 1.8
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
    speed_mps: 0.3
