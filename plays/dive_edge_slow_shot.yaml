# Edge play (issue 13): dive at a slow shot (2.5 m/s from 2.5-3.5 m, still rolling at 1-1.5 m/s
# when it reaches the goal): the dive must still meet it, not overshoot and let it roll past.
description: dive into a slow shot at a random point of our goal
skill: dive
timeout_s: 7
ball:
  position: [[-2.0, -1.0], [-1.2, 1.2]]
ours:
  - id: 0
    position: [[-4.3, -4.2], [-0.15, 0.15]]
    heading_deg: 0
    skill: dive
theirs:
  - id: 0
    position: [[-0.6, 0.0], [-1.0, 1.0]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 2.5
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
