# Edge play (issue 13): a hard shot that misses wide (it crosses our goal line 0.9-1.3 m off the
# middle, well outside the posts) is no shot to dive at: the goalie must say so (is_valid false)
# and stay set in its area near the goal mouth, not throw itself after the ball, until the ball
# has come back off the end wall.
description: "a shot going wide is not dive's job: the goalie stays set in its area"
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
    target: [-4.5, [0.9, 1.3]]
    kick_speed_mps: 6.0
    speed_mps: 2.0
    wait_s: 0.3
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
    margin_m: -0.05
  - always: robot_near_point
    robot: 0
    point: [-4.25, 0.0]
    distance_m: 0.6
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    speed_mps: 0.1
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.1
    hold_s: 0.3
