# Edge play (issue 13): the ball lies 3-7 cm from the touch-line wall and the receiver is in the
# field: the passer cannot get behind the ball facing the receiver, so this is not
# pass_to_teammate's job (pull_ball_off_wall's first). The skill must say so (is_valid false) and
# wait beside the ball, clear of the wall, instead of pushing into it for the whole timeout.
description: "a ball against the wall is not pass_to_teammate's job: it says so and waits clear of the wall"
skill: pass_to_teammate
timeout_s: 8
ball:
  position: [[-1.0, 0.0], [3.23, 3.27]]
ours:
  - id: 0
    position: [[-2.0, -1.0], [1.0, 2.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[0.0, 1.5], [-0.5, 0.5]]
    heading_deg: [-180, 180]
    skill: receive_pass
    args: {passer_id: 0}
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
