# Edge play (issue 13): a ball rolling into our defense area is the goalie's, not cut_goal's. The
# ball starts just in front of the area and rolls slowly into it (0.8-1.2 m/s); the defender must
# say the situation is not its job (is_valid false) and stand still outside the area.
description: "a ball in our defense area is not cut_goal's job: it says so and waits outside"
skill: cut_goal
timeout_s: 6
ball:
  position: [[-3.0, -2.7], [-0.6, 0.6]]
  speed_mps: [0.8, 1.2]
  direction_deg: [160, 200]
ours:
  - id: 0
    position: [[-2.8, -2.2], [-1.5, 1.5]]
    heading_deg: [-180, 180]
    skill: cut_goal
validations:
  - always: robot_outside_defense_areas
    robot: 0
  - eventually: skill_not_valid
    robot: 0
    hold_s: 0.5
  - eventually: robot_speed_below
    robot: 0
    speed_mps: 0.05
    hold_s: 0.5
