# System parameters: the field, the robots, the ball and the loop.
# Not a skill's file: every skill sees these as `self.system`.
# Field values follow the SSL rules (2025/2026). Units are in the key names.

division: B                 # B (9 x 6 m, 6 robots a team) or A (12 x 9 m, 11 a team); a play may override

divisions:
  A:
    field_length_m: 12.0          # between the goal lines
    field_width_m: 9.0            # between the touch lines
    boundary_width_m: 0.3         # field line to wall, along the touch lines
    goal_boundary_width_m: 0.6    # goal line to wall (0.6 m in A from 2026)
    goal_width_m: 1.8             # inner width, between the posts
    goal_depth_m: 0.18
    goal_height_m: 0.16
    defense_area_width_m: 3.6     # along the goal line
    defense_area_depth_m: 1.8     # into the field
    penalty_mark_distance_m: 8.0  # from the goal it faces
    center_circle_radius_m: 0.5
    robots_per_team: 11
  B:
    field_length_m: 9.0
    field_width_m: 6.0
    boundary_width_m: 0.3
    goal_boundary_width_m: 0.3
    goal_width_m: 1.0
    goal_depth_m: 0.18
    goal_height_m: 0.16
    defense_area_width_m: 2.0
    defense_area_depth_m: 1.0
    penalty_mark_distance_m: 6.0
    center_circle_radius_m: 0.5
    robots_per_team: 6

robot:
  radius_m: 0.09                  # fits the 0.18 m cylinder of the rules
  height_m: 0.15
  front_distance_m: 0.075         # centre to the flat front (the mouth); 0.1 m wide mouth
  mass_kg: 2.2
  max_speed_mps: 3.0
  max_acceleration_mps2: 3.0
  max_angular_speed_radps: 8.0
  max_angular_acceleration_radps2: 30.0
  max_kick_speed_mps: 6.5         # the rules' cap; faster commands are clipped
  chip_angle_deg: 45.0            # launch angle of a chip kick
  dribbler_hold_force_n: 0.6      # the most the dribbler pulls the ball with; more and it slips out
  mouth_catch_distance_m: 0.015   # ball surface this close to the mouth counts as in the mouth

ball:
  radius_m: 0.02135
  mass_kg: 0.046
  sliding_deceleration_mps2: 3.0  # just after a kick the ball slides (until 5/7 of its speed)
  rolling_deceleration_mps2: 0.35 # then rolls
  wall_restitution: 0.6
  robot_restitution: 0.3
  bounce_restitution: 0.5         # vertical, when a chipped ball lands

loop:
  vision_rate_hz: 60.0            # frames a second; skills run once a frame
  physics_substeps: 3             # physics steps a frame, at least (60 Hz x 3 = 180 Hz)
  max_ball_travel_m: 0.02         # a faster ball's frame gets more steps: it moves at most this
                                  # far in one, under its radius (4 steps above 3.6 m/s, 6 at 6.5)
  solver_iterations: 6            # Chipmunk's solver passes a physics step (its default is 10;
                                  # 6 kept every physics test and the success table, 40% cheaper)
