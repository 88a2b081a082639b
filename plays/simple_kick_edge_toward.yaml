# Edge play: simple_kick: the ball rolls back toward the kicker at 0.5-1 m/s from their half: the robot
# must meet it, and a kick taken while it still slides sideways must still go where it aims (the
# kicker adds the robot's own velocity to the ball's).
description: score past a goalie from a ball rolling back toward the kicker at 0.5-1 m/s
skill: simple_kick
timeout_s: 8
ball:
  position: [[2.5, 3.2], [-1.0, 1.0]]
  speed_mps: [0.5, 1.0]
  toward: [[0.5, 1.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[0.5, 1.5], [-1.0, 1.0]]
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
