# Skill play: acquire_possession with a free ball lying still (the approach case).
# The ball lies anywhere in the middle of the field; the robot starts anywhere on our half
# facing anywhere, with a static opponent near the ball as an obstacle. It must hold the ball.
description: get a free ball that lies still, an opponent standing near it
skill: acquire_possession
timeout_s: 6
ball:
  position: [[-1.5, 1.5], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-4.0, -2.0], [-2.5, 2.5]]
    heading_deg: [-180, 180]
    skill: acquire_possession
theirs:
  - id: 0
    position: [[-1.5, 1.5], [-2.0, 2.0]]
    behaviour: static
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - always: robot_in_field
    robot: 0
