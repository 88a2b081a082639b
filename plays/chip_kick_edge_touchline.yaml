# Edge play (issue 13): chip_kick along the touch line: the ball lies 10-25 cm inside the line
# (the wall 0.4-0.55 m away), a defender stands in the way 0.8-1.2 m on, and the target is further
# along the line. The robot has to line up between the ball and the wall side of the field.
description: chip along the touch line over a defender standing in the way
skill: chip_kick
timeout_s: 9
ball:
  position: [[-1.5, -0.5], [2.75, 2.9]]
ours:
  - id: 0
    position: [[-3.0, -2.2], [1.0, 2.5]]
    heading_deg: [-180, 180]
    skill: chip_kick
    args: {target: [2.0, 2.6]}
theirs:
  - id: 0
    position: [[0.0, 0.3], [2.6, 2.9]]
    heading_deg: 180
    behaviour: static
validations:
  - eventually: ball_low_near_point
    point: [2.0, 2.6]
    distance_m: 0.4
    height_m: 0.08
  - always: ball_clear_of_opponents
  - always: robot_in_field
    robot: 0
    margin_m: 0.2
