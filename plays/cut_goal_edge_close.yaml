# Edge play (issue 13): cut_goal with the shooter close, 1.5-2 m in front of our goal line (just
# beyond the defense area): the cover point is squeezed against the front of the area, there is
# little time, and the shot (5 m/s) must be stopped without stepping into the area.
description: a defender outside the defense area stops a 5 m/s shot from close in
skill: cut_goal
timeout_s: 7
ball:
  position: [[-3.0, -2.5], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[-3.2, -2.8], [-1.2, 1.2]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[-1.8, -1.4], [-1.2, 1.2]]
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
