# Skill play: pull_ball_off_wall given a ball that lies in a corner (their right corner,
# x = +4.8, y = -3.3). As in 2002, the wall skill must see it is a corner ball and hand over to
# pull_ball_off_corner; the pull still ends with the ball held back in the field.
description: the wall skill hands a corner ball over to pull_ball_off_corner
skill: pull_ball_off_wall
timeout_s: 8
ball:
  position: [[4.62, 4.779], [-3.279, -3.12]]
ours:
  - id: 0
    position: [[0.5, 3.0], [-1.5, 2.0]]
    heading_deg: [-180, 180]
    skill: pull_ball_off_wall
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
