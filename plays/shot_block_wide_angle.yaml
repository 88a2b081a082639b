# Skill play: shot_block from a sharp angle. The ball lies near our goal line, wide on the
# left (1.3-2.3 m off the middle); an opponent walks up behind it and shoots (4 m/s) at a
# random point of our goal: near post, far post or the middle. From there the shot line
# runs almost along the goal line, so the goalie must hug the near post side without
# leaving the far post open.
description: goalie stops a 4 m/s shot from a sharp angle near our goal line
skill: shot_block
timeout_s: 7
ball:
  position: [[-4.1, -3.0], [1.3, 2.3]]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-3.4, -2.4], [2.5, 2.8]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 4.0
    speed_mps: 1.5
    wait_s: 0.5
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
