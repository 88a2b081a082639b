# Edge play: simple_kick with an opponent standing on the straight line from the robot to the ball.
description: get round an opponent standing between the robot and the ball, then score past a goalie
skill: simple_kick
timeout_s: 10
ball:
  position: [[1.5, 2.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-1.0, -0.5], [-0.5, 0.5]]
    heading_deg: [-90, 90]
    skill: simple_kick
theirs:
  - id: 0
    position: [4.3, 0.0]
    heading_deg: 180
    behaviour: goalie
    speed_mps: 1.0
  - id: 1
    position: [[0.5, 0.8], [-0.3, 0.3]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_in_goal
    goal: theirs
  - always: robot_in_field
    robot: 0
