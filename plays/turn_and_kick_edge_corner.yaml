# Edge play: turn_and_kick: a ball in their corner: pull_ball_off_wall hands it on to
# pull_ball_off_corner, and once it is back in the field on the dribbler the robot turns and kicks.
description: take a ball lying in their corner, bring it off the walls, turn and kick it to a spot in the field
skill: turn_and_kick
timeout_s: 10
ball:
  position: [[4.62, 4.75], [-3.25, -3.12]]
ours:
  - id: 0
    position: [[2.0, 3.5], [-2.0, 0.0]]
    heading_deg: [-180, 180]
    skill: turn_and_kick
    args: {target: [2.0, 0.5]}
validations:
  - eventually: ball_near_point
    point: [2.0, 0.5]
    distance_m: 0.3
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
