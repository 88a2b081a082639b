# Edge play: cut_goal: the defender starts off to the far side of the defense area; the 5 m/s shot
# comes from the other wing.
description: a defender starting off to the far side of the defense area stops a 5 m/s shot from an angle
skill: cut_goal
timeout_s: 7
ball:
  position: [[-2.0, -1.0], [1.5, 2.2]]
ours:
  - id: 0
    position: [[-3.3, -3.0], [-1.8, -1.3]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[-0.5, 0.0], [2.0, 2.6]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 5.0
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
