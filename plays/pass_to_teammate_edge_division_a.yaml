# Edge play (issue 13): pass_to_teammate on the Division A field over 7-9 m: near the longest
# pass a receiver can take (the kick is hard, the ball slides and then rolls a long way), the aim
# must be good to a fraction of a degree.
description: Division A, pass 7-9 m to a teammate running receive_pass
skill: pass_to_teammate
division: A
timeout_s: 10
ball:
  position: [[-4.0, -3.5], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-5.0, -4.5], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: pass_to_teammate
    args: {receiver_id: 1}
  - id: 1
    position: [[3.5, 4.5], [-3.0, 3.0]]
    heading_deg: [-180, 180]
    skill: receive_pass
    args: {passer_id: 0}
validations:
  - eventually: robot_has_ball
    robot: 1
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
  - always: robot_in_field
    robot: 1
