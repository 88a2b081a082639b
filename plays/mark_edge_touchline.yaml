# Edge play (issue 13): mark an opponent loitering by the touch line (0.2-0.4 m inside it) near
# our corner; the pass (4 m/s) comes down the wing. The marker's place is squeezed between the
# opponent and the line, and it must never leave the field.
description: shadow an opponent on the touch line and cut out the pass down the wing
skill: mark
timeout_s: 9
ball:
  position: [[0.0, 0.5], [1.2, 1.8]]
ours:
  - id: 0
    position: [[-1.8, -1.0], [0.5, 1.5]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 0
    position: [[0.9, 1.2], [1.2, 1.8]]
    behaviour: kick_to
    target: [-2.8, 2.7]
    kick_speed_mps: 4.0
    speed_mps: 0.8
    wait_s: 1.5
  - id: 1
    position: [[-3.0, -2.6], [2.6, 2.8]]
    behaviour: path
    path: [[-3.0, 2.7], [-2.6, 2.7]]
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
