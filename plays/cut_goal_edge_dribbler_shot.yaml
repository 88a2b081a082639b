# Edge play: cut_goal: the shooter dribbles across for 1.5 s before a 5 m/s shot from the wing:
# the defender must follow the ball's line and be there when the shot comes.
description: a defender outside the area stops a 5 m/s shot taken after the shooter dribbles across
skill: cut_goal
timeout_s: 8
ball:
  position: [[-1.5, -0.5], [-2.0, -1.0]]
ours:
  - id: 0
    position: [[-3.2, -2.5], [-1.2, 1.2]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[-0.5, 0.5], [-2.2, -1.6]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 5.0
    speed_mps: 1.0
    wait_s: 1.5
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_outside_defense_areas
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
