# Edge play (issue 13): dribble_point to a point behind the robot: the ball lies between the
# robot and its own goal side, the target 2-3 m back the way the robot came and off to one side.
# It must go round the ball to take it facing the target, then carry it back.
description: carry the ball to a point behind the robot, the way it came
skill: dribble_point
timeout_s: 12
ball:
  position: [[0.0, 0.5], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[1.0, 1.5], [-1.0, 1.0]]
    heading_deg: 180
    skill: dribble_point
    args: {target: [-2.0, 1.5]}
validations:
  - eventually: ball_near_point
    point: [-2.0, 1.5]
    distance_m: 0.12
    hold_s: 0.3
  - eventually: robot_has_ball
    robot: 0
  - always: robot_in_field
    robot: 0
