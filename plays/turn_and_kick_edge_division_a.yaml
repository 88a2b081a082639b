# Edge play: turn_and_kick in Division A, back to their goal 3.5-5 m out: turn with the ball and
# put it inside the left post (0.45 m in from it), a spot kick from far out.
description: take a Division A ball with the back to their goal, turn and score inside the post from afar
skill: turn_and_kick
division: A
timeout_s: 8
params:
  turn_and_kick: {kick_speed_mps: 6.0}
ball:
  position: [[1.0, 2.0], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[2.6, 3.2], [-1.0, 1.0]]
    skill: turn_and_kick
    args: {target: [6.0, 0.45]}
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
