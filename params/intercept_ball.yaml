# intercept_ball: meet a rolling ball on its path and take it into the mouth.
# Types and bounds: InterceptBallParams in skills/intercept_ball.py. Saved edits apply next frame.

slow_ball_speed_mps: 0.35   # below this the ball is just collected (move_to_ball); raise it for a lazier robot
slow_hysteresis_mps: 0.05   # keeps it from flipping between collecting and intercepting
flee_angle_deg: 57.0        # ball moving this close to straight away from the robot: chase it
lead_time_s: 0.4            # arrive this long before the ball; raise it if the ball beats the robot
lead_time_step_s: 0.1       # added to the lead time after each miss; 0 turns adaptation off
max_lead_time_s: 0.8        # the adapted lead time stays below this
search_steps_count: 5       # bisection steps along the ball's path; more is more precise, slower
path_samples_count: 8       # points tried along the ball's path (the first one in time is then bisected)
arrive_speed_mps: 0.0       # arrive at the meeting point standing; raise it to meet the ball on the run
keep_slack_s: 0.2           # keep last frame's meeting point while at most this late for it (no jumping)
late_frames_count: 3        # ... and look for a new one only after this many frames running too late for it
receive_radius_frac: 0.7    # on the ball's line within this many robot radii: receive
receive_exit_frac: 2.0      # and keep receiving until this many radii off it (drift while braking)
field_margin_m: 0.1         # meeting and chase points stay this far inside the field lines
cushion_m: 0.05             # gives back this far as the ball arrives; raise it if the ball bounces off
chase_lookahead_s: 0.3      # chases where a fleeing ball will be; raise it for fast balls
miss_distance_m: 0.15       # the ball this far past the robot counts as a miss
