# Edge play: simple_kick: a still ball 0.7-1.2 m from their goal line and 1.2-1.8 m to the side: a
# sharp-angle shot past a goalie.
description: score from a still ball at a sharp angle near their goal line, past a goalie
skill: simple_kick
timeout_s: 8
ball:
  position: [[3.3, 3.8], [1.2, 1.8]]
ours:
  - id: 0
    position: [[1.0, 2.5], [-1.5, 1.5]]
    heading_deg: [-180, 180]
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
