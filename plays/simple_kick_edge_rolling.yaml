# Edge play: simple_kick at a ball rolling slowly across their half.
description: score past a goalie from a ball rolling across their half at 0.3-0.7 m/s
skill: simple_kick
timeout_s: 9
ball:
  position: [[1.0, 2.5], [-1.5, 1.5]]
  speed_mps: [0.3, 0.7]
  direction_deg: [-180, 180]
ours:
  - id: 0
    position: [[-1.0, 0.0], [-2.0, 2.0]]
    heading_deg: [-90, 90]
    skill: simple_kick
theirs:
  - id: 0
    position: [4.3, 0.0]
    heading_deg: 180
    behaviour: goalie
    speed_mps: 1.0
validations:
  - eventually: ball_in_goal
    goal: theirs
  - always: robot_in_field
    robot: 0
