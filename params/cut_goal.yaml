# cut_goal: a defender between the ball and our goal, out in front of the defense area.
# Types and bounds: CutGoalParams in skills/cut_goal.py. Saved edits apply next frame.

coverage_frac: 0.85        # stands at this fraction of the distance where its body just covers the goal; lower it for more margin
coverage_step_frac: 0.1    # taken off the coverage fraction after a shot got past; 0 turns that adaptation off
min_coverage_frac: 0.4     # the adapted coverage fraction stays above this
min_ball_distance_m: 0.35  # never stands closer to the ball; raise it if it collides with the shooter
area_margin_m: 0.05        # keeps the centre this far outside our defense area; raise it if it touches the area
post_margin_m: 0.05        # covers the goal as if it were this much wider each side; raise it against shots in off the post
lead_time_s: 0.1           # covers from where a moving ball will be this much later; raise it if it lags a rolling ball
lead_time_step_s: 0.05     # added to the lead time after being out of position too long; 0 turns that adaptation off
max_lead_time_s: 0.5       # the adapted lead time stays below this
approach_decel_mps2: 2.0   # brakes for the cover point as if it could only decelerate this hard; lower it if it overshoots
shot_speed_mps: 0.6        # a ball this fast toward our goal is a shot; lower it to react earlier
out_of_position_m: 0.1     # this far from the cover point is out of position
patience_s: 1.0            # frustrated after being out of position this long; lower it to adapt sooner
