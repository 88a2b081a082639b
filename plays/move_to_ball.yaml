# Skill play: move_to_ball. The robot starts anywhere on our half, the ball lies still
# somewhere ahead; it must end with the ball in its mouth, facing their goal.
# Every number may be a [lo, hi] range: drawn per trial from the run's seed.
description: reach a still ball from a random side and face their goal
skill: move_to_ball
timeout_s: 8
ball:
  position: [[-1.0, 2.5], [-2.0, 2.0]]
ours:
  - id: 0
    position: [[-3.5, -1.5], [-2.5, 2.5]]
    heading_deg: [-180, 180]
    skill: move_to_ball
    args: {target: [4.5, 0.0]}
validations:
  - eventually: robot_has_ball
    robot: 0
    hold_s: 0.1
  - eventually: robot_faces_point
    robot: 0
    point: [4.5, 0.0]
    tolerance_deg: 10
  - always: robot_in_field
    robot: 0
