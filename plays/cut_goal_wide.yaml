# Skill play: cut_goal from a wide angle. The ball lies out on the right wing, level with
# the front of our defense area (1.7-2.6 m off the middle); an opponent walks up and shoots
# (5 m/s) at a random point of our goal. The covering point is squeezed against the side
# of the defense area: the defender must cover from there without stepping into it.
description: a defender outside the defense area stops a 5 m/s shot from the wing
skill: cut_goal
timeout_s: 7
ball:
  position: [[-3.2, -2.2], [-2.6, -1.7]]
ours:
  - id: 0
    position: [[-3.0, -2.2], [-1.0, 1.0]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[-2.4, -1.6], [-2.8, -2.6]]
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
