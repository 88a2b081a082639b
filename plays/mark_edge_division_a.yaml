# Edge play (issue 13): mark on the Division A field against a long pass (5 m/s over 5-6 m) to
# an opponent loitering in our half; the marker starts 1.5-2.5 m from it.
description: Division A, shadow an opponent and cut out a long pass to it
skill: mark
division: A
timeout_s: 10
ball:
  position: [[1.0, 1.6], [0.5, 1.5]]
ours:
  - id: 0
    position: [[-2.5, -1.5], [-3.0, -2.0]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 0
    position: [[2.0, 2.4], [0.8, 1.6]]
    behaviour: kick_to
    target: [-3.8, -1.5]
    kick_speed_mps: 5.0
    speed_mps: 0.8
    wait_s: 1.5
  - id: 1
    position: [[-4.2, -3.4], [-2.0, -1.0]]
    behaviour: path
    path: [[-4.1, -1.5], [-3.5, -1.5]]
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
