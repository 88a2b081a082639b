# Skill play: pull_ball_off_corner in our right corner (x = -4.8, y = -3.3), the robot coming
# from the far side of the field. A corner next to our own goal: the robot must come in on the
# diagonal without knocking the ball along the end wall toward our goal.
description: recover a ball in our own corner, coming from across the field
skill: pull_ball_off_corner
timeout_s: 10
ball:
  position: [[-4.779, -4.62], [-3.279, -3.12]]
ours:
  - id: 0
    position: [[-1.0, 2.0], [0.0, 2.5]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_corner
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.3
  - eventually: ball_in_field
    hold_s: 0.3
  - eventually: skill_finished
    robot: 0
  - always: robot_in_field
    robot: 0
    margin_m: 0.3
  - always: ball_not_in_goal
    goal: ours
