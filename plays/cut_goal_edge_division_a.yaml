# Edge play (issue 13): cut_goal on the Division A field: a 1.8 m goal and a 3.6 x 1.8 m defense
# area; the shooter hits 6 m/s from 4-6 m anywhere across, at a random point of the goal.
description: Division A, a defender outside the big defense area stops a 6 m/s shot
skill: cut_goal
division: A
timeout_s: 8
ball:
  position: [[-2.0, 0.0], [-2.5, 2.5]]
ours:
  - id: 0
    position: [[-4.0, -3.6], [-2.0, 2.0]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[0.5, 1.2], [-2.5, 2.5]]
    behaviour: kick_to
    target: [-6.0, [-0.8, 0.8]]
    kick_speed_mps: 6.0
    speed_mps: 1.5
    wait_s: 0.8
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_outside_defense_areas
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
