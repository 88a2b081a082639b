# Edge play: shot_block: the goalie starts at one post and the 4 m/s shot goes for the far post.
description: goalie standing at one post stops a 4 m/s shot at the far post
skill: shot_block
timeout_s: 7
ball:
  position: [[-2.5, -1.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-4.35, -4.2], [0.3, 0.45]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-0.6, -0.2], [-1.5, 1.5]]
    behaviour: kick_to
    target: [-4.5, [-0.45, -0.3]]
    kick_speed_mps: 4.0
    speed_mps: 1.5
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
