# Edge play (issue 13): dive at hard shots (6 m/s from 3-4.5 m) aimed just inside a post (0.38-
# 0.46 m off the middle of a 1 m goal): the longest dives the goal allows.
description: dive into a hard shot aimed just inside a post
skill: dive
timeout_s: 5
ball:
  position: [[-1.5, 0.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-4.3, -4.2], [-0.15, 0.15]]
    heading_deg: 0
    skill: dive
theirs:
  - id: 0
    position: [[0.3, 0.8], [-0.5, 0.5]]
    behaviour: kick_to
    target: [-4.5, [0.38, 0.46]]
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
