# Edge play: shot_block: a 4.5 m/s shot from the far wing (2-2.6 m off the centre line) aimed at
# the far post.
description: goalie stops a 4.5 m/s shot from the far wing aimed at the far post
skill: shot_block
timeout_s: 7
ball:
  position: [[-2.0, -1.0], [2.0, 2.6]]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-0.5, 0.0], [2.3, 2.8]]
    behaviour: kick_to
    target: [-4.5, [-0.45, -0.3]]
    kick_speed_mps: 4.5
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
