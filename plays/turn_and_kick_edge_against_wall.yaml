# Edge play: turn_and_kick: a ball lying against the touch-line wall cannot be collected straight on
# (the robot does not fit behind it): turn_and_kick hands it to pull_ball_off_wall, then turns with
# it and kicks it through the spot.
description: "a ball against the wall is not turn_and_kick's: it says so, or gets the ball off first"
skill: turn_and_kick
timeout_s: 8
ball:
  position: [[-0.5, 0.5], [3.24, 3.27]]
ours:
  - id: 0
    position: [[-2.0, -1.0], [1.5, 2.5]]
    heading_deg: [-180, 180]
    skill: turn_and_kick
    args: {target: [-3.0, 0.0]}
validations:
  - eventually: ball_near_point
    point: [-3.0, 0.0]
    distance_m: 0.3
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
