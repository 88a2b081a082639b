# Edge play: simple_kick with the ball against the touch-line wall in their half. The robot
# cannot get behind it, so simple_kick hands it to pull_ball_off_wall first, then shoots.
description: pull a wall ball off the touch line, then score past a goalie
skill: simple_kick
timeout_s: 12
ball:
  position: [[1.0, 3.0], [3.2, 3.279]]
ours:
  - id: 0
    position: [[-1.0, 0.5], [-1.0, 2.0]]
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
    margin_m: 0.3
