# Edge play: shot_block: no shot comes: a holder dribbles across the front of our area and the goalie
# keeps between the ball and our goal, inside the area, ending where the last ball position puts it.
description: goalie keeps between a ball dribbled across the front of our area and the goal, no shot
skill: shot_block
timeout_s: 6
ball:
  position: [[-2.5, -2.2], [-1.6, -1.4]]
ours:
  - id: 0
    position: [[-4.35, -3.7], [-0.9, 0.9]]
    heading_deg: [-180, 180]
    skill: shot_block
theirs:
  - id: 0
    position: [[-2.4, -2.3], [-1.7, -1.6]]
    heading_deg: 90
    behaviour: hold_ball
    path: [[-2.4, 1.6]]
    speed_mps: 0.8
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
  - eventually: robot_near_point
    robot: 0
    point: [-4.3, 0.2]
    distance_m: 0.35
    hold_s: 0.3
