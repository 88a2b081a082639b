# Skill play: cut_goal. The ball lies 3-4.5 m from our goal, anywhere across the field; an
# opponent walks up behind it and shoots (5 m/s) at a random point of our goal. The defender
# starts in front of our defense area and must stand where it hides the goal from the ball,
# without ever entering the defense area (there is no goalie).
description: a defender outside the defense area stops a 5 m/s shot from far
skill: cut_goal
timeout_s: 7
ball:
  position: [[-1.5, 0.0], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-3.2, -2.5], [-1.2, 1.2]]
    heading_deg: [-180, 180]
    skill: cut_goal
theirs:
  - id: 0
    position: [[0.4, 1.0], [-1.5, 1.5]]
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
