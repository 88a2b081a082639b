# shot_block: the goalie stays on the shot line between the ball and our goal.
# Types and bounds: ShotBlockParams in skills/shot_block.py. Saved edits apply next frame.

depth_m: 0.3               # stands this far in front of the goal line; raise it to narrow the angle, lower it against chips
depth_step_m: 0.05         # steps out this much more after a shot got past; 0 turns that adaptation off
max_depth_m: 0.6           # the adapted depth stays below this
lead_time_s: 0.1           # guards where a rolling ball will be this much later; raise it if it lags a moving ball
lead_time_step_s: 0.05     # added to the lead time after each frustration; 0 turns that adaptation off
max_lead_time_s: 0.5       # the adapted lead time stays below this
guard_speed_mps: 2.0       # top speed while guarding and stepping into a shot; lower it if it overshoots
approach_decel_mps2: 2.0   # brakes for the guard point as if it could only decelerate this hard; lower it if it overshoots
dive_slack_s: 0.15         # dives when it cannot step into the shot this long before the ball; raise it to dive sooner
read_shooter_frac: 0.7     # trusts an opponent at the ball this much: 0 guards the bisector, 1 the line it faces; lower it against fakes
post_margin_m: 0.1         # keeps the aim point this far inside the posts; raise it to favour the middle
wall_margin_m: 0.03        # keeps the centre this far inside the defense area; raise it if it steps out
out_of_position_m: 0.08    # this far from the guard point is out of position
patience_s: 1.0            # frustrated after being out of position this long; lower it to adapt sooner
