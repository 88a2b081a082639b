# Edge play: simple_kick in Division A, a still ball 2.5-4 m out, a 1.8 m goal and a goalie.
description: score past a Division A goalie from a still ball 2.5-4 m out
skill: simple_kick
division: A
timeout_s: 9
ball:
  position: [[2.0, 3.5], [-2.5, 2.5]]
ours:
  - id: 0
    position: [[-1.0, 1.0], [-3.0, 3.0]]
    heading_deg: [-90, 90]
    skill: simple_kick
theirs:
  - id: 0
    position: [5.8, 0.0]
    heading_deg: 180
    behaviour: goalie
    speed_mps: 1.0
validations:
  - eventually: ball_in_goal
    goal: theirs
  - always: robot_in_field
    robot: 0
