# Edge play: simple_screen: the chaser comes at the ball from the side (2.1-3.4 m off, 1.5 m/s) while
# our robot starts 1-2 m behind the ball: it must cross in front of the chaser's way and hold it
# off. From closer than about 2 m the chaser wins the race on the robots' limits alone.
description: keep a chaser coming at the ball from the side, from 2.1-3.4 m, off it
skill: simple_screen
timeout_s: 8
ball:
  position: [[-1.0, -0.5], [-0.5, 0.5]]
ours:
  - id: 0
    position: [[-2.3, -1.8], [-0.5, 0.5]]
    heading_deg: [-180, 180]
    skill: simple_screen
    args: {opponent_id: 0}
theirs:
  - id: 0
    position: [[-1.3, -0.3], [2.6, 2.9]]
    behaviour: chase_ball
    speed_mps: 1.5
validations:
  - always: ball_away_from_opponent
    opponent: 0
    distance_m: 0.25
  - always: robot_in_field
    robot: 0
  - eventually: skill_finished
    robot: 0
    hold_s: 2.0
