# Edge play: intercept_ball with a fast ball crossing the field from their far corner.
# The ball starts in their left corner and crosses at 2.5-4 m/s, 20-50 degrees off the field's
# length, toward our right; the robot starts on that far side of our half. Its meeting point
# must hold from frame to frame (the time estimate brakes), it must stand on the line when the
# ball comes, and never follow the ball out of the field.
description: meet a 2.5-4 m/s ball crossing from their far corner at 20-50 degrees
skill: intercept_ball
timeout_s: 6
ball:
  position: [[3.6, 4.2], [2.2, 2.7]]
  speed_mps: [2.5, 4.0]
  direction_deg: [200, 230]
ours:
  - id: 0
    position: [[-2.5, -0.5], [-2.6, -1.2]]
    heading_deg: [-180, 180]
    skill: intercept_ball
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.2
  - always: robot_in_field
    robot: 0
