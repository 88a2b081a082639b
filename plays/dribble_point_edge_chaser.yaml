# Edge play: dribble_point: an opponent chases the ball from the side while the robot carries it 3 m.
description: carry the ball 3 m to a point while an opponent chases the ball from the side
skill: dribble_point
timeout_s: 10
ball:
  position: [[-1.5, -1.0], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.5, -2.0], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [1.5, 0.0]}
theirs:
  - id: 0
    position: [[0.0, 1.0], [-2.8, -2.2]]
    behaviour: chase_ball
    speed_mps: 0.6
validations:
  - eventually: ball_near_point
    point: [1.5, 0.0]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
