# Edge play: shot_block against a slow 1.5-2 m/s shot from far out, aimed at a post: it arrives
# late and slides toward the post, so the goalie must keep stepping with it, not stand still.
description: goalie stops a slow shot from far out aimed inside a post
skill: shot_block
timeout_s: 9
ball:
  position: [[-1.0, 0.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[0.4, 0.8], [-1.5, 1.5]]
    behaviour: kick_to
    target: [-4.5, [0.3, 0.42]]
    kick_speed_mps: 2.2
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
