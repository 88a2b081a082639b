# Skill play: strip_ball against an opponent dribbling the ball round a square at 0.8 m/s.
# The opponent (hold_ball with a path) takes the ball next to it and drives its loop with it,
# turning at each corner; our robot starts on our side and must take the ball off it on the move.
description: take the ball off an opponent that dribbles it round a square
skill: strip_ball
timeout_s: 10
ball:
  position: [[0.6, 1.0], [-0.6, 0.6]]
ours:
  - id: 0
    position: [[-3.0, -2.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: strip_ball
theirs:
  - id: 0
    position: [[0.6, 1.0], [-1.0, 1.0]]
    behaviour: hold_ball
    path: [[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]]
    speed_mps: 0.8
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
