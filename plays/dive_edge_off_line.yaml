# Edge play: dive: the goalie starts 0.25-0.35 m off the centre and facing anywhere; the shot goes
# for the other half of the goal.
description: dive into a hard shot with the goalie starting 0.3 m off the centre, toward the far post
skill: dive
timeout_s: 5
ball:
  position: [[-1.5, 0.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-4.3, -4.0], [0.25, 0.35]]
    heading_deg: [-180, 180]
    skill: dive
theirs:
  - id: 0
    position: [[0.3, 0.8], [-0.5, 0.5]]
    behaviour: kick_to
    target: [-4.5, [-0.4, 0.0]]
    kick_speed_mps: 6.0
    speed_mps: 2.0
    wait_s: 0.3
validations:
  - always: ball_not_in_goal
    goal: ours
  - always: robot_in_our_defense_area
    robot: 0
  - eventually: opponent_kicked
  - eventually: ball_cleared
    goal: ours
    hold_s: 0.1
