# Edge play (issue 13): move_to_ball with an opponent standing still on the straight line from
# the robot to the ball, halfway: the robot must go round it (navigation beneath the Destination)
# and still take the ball facing their goal.
description: reach a still ball past an opponent standing on the straight way to it
skill: move_to_ball
timeout_s: 9
ball:
  position: [[0.0, 0.5], [-0.3, 0.3]]
ours:
  - id: 0
    position: [[-3.0, -2.5], [-0.3, 0.3]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [4.5, 0.0]}
theirs:
  - id: 0
    position: [[-1.5, -1.0], [-0.1, 0.1]]
    heading_deg: 0
    behaviour: static
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.1
  - eventually: robot_faces_point
    robot: 0
    point: [4.5, 0.0]
    tolerance_deg: 10
  - always: robot_in_field
    robot: 0
