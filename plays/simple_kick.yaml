# Skill play: simple_kick against a goalie that follows the ball.
# The ball lies still in their half; the robot must shoot past the goalie into their goal.
description: score past a goalie from a still ball in their half
skill: simple_kick
timeout_s: 8
ball:
  position: [[1.0, 2.5], [-1.5, 1.5]]
ours:
  - id: 0
    position: [[-1.0, 0.0], [-2.0, 2.0]]
    heading_deg: [-90, 90]
    skill: simple_kick
theirs:
  - id: 0
    position: [4.3, 0.0]
    heading_deg: 180
    behaviour: goalie
    speed_mps: 1.0
validations:
  - eventually: ball_in_goal
    goal: theirs
  - always: robot_in_field
    robot: 0
