# Edge play: rotate_around_ball on the Division A field, starting 1.5-3 m away on the goal side.
description: come from afar on the goal side and orbit a Division A ball to face their goal
skill: rotate_around_ball
division: A
timeout_s: 7
ball:
  position: [[-2.0, 2.0], [-3.0, 3.0]]
ours:
  - id: 0
    position: [[3.5, 4.5], [-3.0, 3.0]]
    heading_deg: [-180, 180]
    skill: rotate_around_ball
validations:
  - eventually: skill_finished
    robot: 0
    hold_s: 0.2
  - eventually: robot_faces_point
    robot: 0
    point: [6.0, 0.0]
    tolerance_deg: 5
  - always: ball_speed_below
    speed_mps: 0.02
  - always: robot_in_field
    robot: 0
