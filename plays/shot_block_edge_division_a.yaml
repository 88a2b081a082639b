# Edge play: shot_block in Division A (a 1.8 m goal, a 3.6 x 1.8 m defense area), 5 m/s shots.
description: Division A goalie stops a 5 m/s shot from 3-4.5 m
skill: shot_block
division: A
timeout_s: 7
ball:
  position: [[-3.0, -1.5], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-5.8, -5.0], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-1.0, -0.5], [-2.0, 2.0]]
    behaviour: kick_to
    target: [-6.0, [-0.75, 0.75]]
    kick_speed_mps: 5.0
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
