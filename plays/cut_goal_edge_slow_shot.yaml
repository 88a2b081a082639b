# Edge play (issue 13): cut_goal against a slow shot (2.5 m/s, a roller that still reaches
# the goal) from 3-4 m: the ball is slow enough to tempt an early step, and it must still be
# stopped outside the defense area.
description: a defender outside the defense area stops a slow rolling shot
skill: cut_goal
timeout_s: 9
ball:
  position: [[-1.5, -0.8], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-3.2, -2.5], [-1.2, 1.2]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[0.0, 0.6], [-1.5, 1.5]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.4]]
    kick_speed_mps: 2.5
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
