# Edge play: mark: the marked opponent stands still by our defense area and the pass goes to it
# from their half: the marker must cut it out without entering the area.
description: mark a still opponent by our defense area and cut out the pass to it
skill: mark
timeout_s: 9
ball:
  position: [[0.5, 1.0], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-1.5, -0.5], [1.0, 2.0]]
    heading_deg: [-180, 180]
    skill: mark
    args: {opponent_id: 1}
theirs:
  - id: 0
    position: [[1.2, 1.5], [-1.0, 1.0]]
    behaviour: kick_to
    target: [-3.0, [-1.6, -1.2]]
    kick_speed_mps: 3.5
    speed_mps: 0.8
    wait_s: 1.5
  - id: 1
    position: [[-3.1, -2.9], [-1.6, -1.2]]
    behaviour: static
validations:
  - always: ball_away_from_opponent
    opponent: 1
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - always: robot_outside_defense_areas
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_speed_below
    speed_mps: 0.4
