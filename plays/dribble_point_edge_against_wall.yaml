# Edge play (issue 13): the ball lies 3-7 cm from the touch-line wall and the point is in the
# field: the robot cannot get behind the ball facing the point, so this is not dribble_point's
# job (pull_ball_off_wall's first). The skill must say so (is_valid false) and wait beside the
# ball, clear of the wall, instead of pushing into it for the whole timeout.
description: "a ball against the wall is not dribble_point's job: it says so and waits clear of the wall"
skill: dribble_point
timeout_s: 8
ball:
  position: [[-2.0, 1.0], [-3.27, -3.23]]
ours:
  - id: 0
    position: [[-3.0, 1.0], [-2.0, -0.5]]
    heading_deg: [-180, 180]
    skill: dribble_point
    args: {target: [1.5, 0.0]}
validations:
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 0.5
  - eventually: robot_near_ball
    robot: 0
    distance_m: 0.6
  - always: robot_in_field
    robot: 0
    margin_m: 0.2
