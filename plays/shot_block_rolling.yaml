# Skill play: shot_block against a rolling ball. The ball rolls across the field in front of
# our goal (0.6-1.2 m/s, to the left and a little toward our goal); the goalie has to slide along with it on the shot line,
# and then an opponent runs onto the ball and shoots (4 m/s) at a random point of our goal.
description: goalie tracks a ball rolling across, then stops the shot that follows
skill: shot_block
timeout_s: 8
ball:
  position: [[-2.6, -1.6], [-1.4, -0.4]]
  speed_mps: [0.6, 1.2]
  direction_deg: [60, 150]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-0.8, -0.4], [-0.5, 0.5]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 4.0
    speed_mps: 2.0
    wait_s: 1.0
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
