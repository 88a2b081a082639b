# Skill play: turn_and_kick under pressure, a shot at their goal.
# The robot starts between the ball and their goal, facing the ball (its back to the goal): it
# must take the ball straight on, turn round with it and shoot before an opponent that
# charges the ball from the side gets there.
description: take a ball with the back to their goal, turn with it and score before a chaser arrives
skill: turn_and_kick
timeout_s: 8
params:
  turn_and_kick: {kick_speed_mps: 6.0}
ball:
  position: [[1.0, 2.0], [-1.0, 1.0]]
ours:
  - id: 0
    position: [[2.6, 3.2], [-0.8, 0.8]]
    skill: turn_and_kick
theirs:
  - id: 0
    position: [[0.5, 2.5], [-2.8, -2.2]]
    behaviour: chase_ball
    speed_mps: 1.0
validations:
  - eventually: ball_in_goal
    goal: theirs
  - always: robot_in_field
    robot: 0
