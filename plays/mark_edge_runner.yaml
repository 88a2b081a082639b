# Edge play (issue 13): mark an opponent running hard (1.5 m/s) up and down a 2 m lane across our
# half; the pass (3 m/s) goes to a point of its lane after 2 s. The marker must keep up with the
# runner on the line from the ball and still cut the pass out.
description: shadow an opponent running across our half and cut out the pass to its lane
skill: mark
timeout_s: 10
ball:
  position: [[0.5, 1.0], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-1.8, -1.0], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 0
    position: [[1.4, 1.7], [-0.3, 0.3]]
    behaviour: kick_to
    target: [-2.2, 0.0]
    kick_speed_mps: 3.0
    speed_mps: 0.8
    wait_s: 2.0
  - id: 1
    position: [[-2.4, -2.0], [-1.0, 1.0]]
    behaviour: path
    path: [[-2.2, -1.0], [-2.2, 1.0]]
    speed_mps: 1.5
validations:
  - always: ball_away_from_opponent
    opponent: 1
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_speed_below
    speed_mps: 0.4
