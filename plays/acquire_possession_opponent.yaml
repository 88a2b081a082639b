# Skill play: acquire_possession against an opponent that takes the ball and dribbles it away
# (the strip case). The opponent (hold_ball) grabs the ball next to it and carries it along a
# path toward our goal at 0.7 m/s; the robot starts on our side and must end up holding the ball.
description: get the ball back from an opponent dribbling it toward our goal
skill: acquire_possession
timeout_s: 10
ball:
  position: [[0.5, 1.5], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-3.5, -2.0], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: acquire_possession
theirs:
  - id: 0
    position: [[0.5, 1.5], [-1.8, 1.8]]
    behaviour: hold_ball
    path: [[-3.0, 0.0], [1.5, 0.0]]
    speed_mps: 0.7
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.5
  - always: robot_in_field
    robot: 0
