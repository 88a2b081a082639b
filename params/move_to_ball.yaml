# move_to_ball: arrive at the ball, mouth on it, facing a target.
# Types and bounds: MoveToBallParams in skills/move_to_ball.py. Saved edits apply next frame.

behind_distance_m: 0.30     # lines up this far behind the ball; raise it if the robot clips the ball turning in
clearance_m: 0.10           # gap kept while going round the ball; raise it if the robot knocks the ball away
approach_speed_mps: 0.8     # final approach speed; lower it if the ball bounces off the mouth
align_tolerance_deg: 8.0    # heading error allowed before approaching; lower it for more precise aims
lateral_tolerance_m: 0.03   # off-line error allowed in the final approach; raise it if it keeps re-lining up
ball_lookahead_s: 0.15      # aims where a rolling ball will be; raise it for faster balls
max_lookahead_s: 1.0        # a rolling ball is met where it rolls to while the robot gets there, this far ahead at most; 0 keeps to ball_lookahead_s
patience_s: 1.5             # frustrated after this long without progress; raise it for long approaches
widen_step_m: 0.08          # extra berth taken after each frustration; 0 turns adaptation off
wall_margin_m: 0.04         # the body keeps this far from the walls (centre 0.17 m past the line at most); a ball where it cannot sit behind it is not this skill's (it waits)
