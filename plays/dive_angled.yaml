# Skill play: dive at a hard shot from an angle. The ball lies out on the left, 1.4-2.4 m
# in front of our goal line and 1.5-2.4 m off the middle; an opponent shoots (6 m/s) at a
# random point of our goal. The shot crosses the goalie's line at a slant, so the straight
# dive along the line is often too slow: the skill has to cut the ball's path instead.
description: dive into a hard shot coming from the side
skill: dive
timeout_s: 5
ball:
  position: [[-3.1, -2.1], [1.5, 2.4]]
ours:
  - id: 0
    position: [[-4.3, -4.1], [-0.15, 0.15]]
    heading_deg: 0
    skill: dive
theirs:
  - id: 0
    position: [[-2.2, -1.4], [2.5, 2.8]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 6.0
    speed_mps: 2.0
    wait_s: 0.3
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
