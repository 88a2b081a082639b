# Edge play (issue 13): dive on the Division A field: a 1.8 m goal, hard shots (6 m/s) from
# 4-6 m at a random point of it; the goalie starts near the middle of the goal mouth.
description: Division A, dive into a hard shot at a random point of the 1.8 m goal
skill: dive
division: A
timeout_s: 5
ball:
  position: [[-2.0, 0.0], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-5.8, -5.6], [-0.15, 0.15]]
    heading_deg: 0
    skill: dive
theirs:
  - id: 0
    position: [[0.8, 1.5], [-1.0, 1.0]]
    behaviour: kick_to
    target: [-6.0, [-0.8, 0.8]]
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
