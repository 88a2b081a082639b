# Edge play: mark: the marker starts 1.5 m from the lane and the pass is played after 0.6 s.
description: take up a mark from 1.5 m away and cut out a pass played after 0.6 s
skill: mark
timeout_s: 9
ball:
  position: [[0.1, 0.7], [0.2, 0.9]]
ours:
  - id: 0
    position: [[-1.6, -0.6], [-2.8, -2.4]]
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
    wait_s: 0.6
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
