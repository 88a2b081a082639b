# pull_ball_off_wall: come at a ball on a wall slantwise, take it on the dribbler, back it off the wall.
# Types and bounds: PullBallOffWallParams in skills/pull_ball_off_wall.py. Saved edits apply next frame.

wall_threshold_m: 0.35         # the ball centre this close to a wall is "on the wall"; raise it to take over sooner
ball_speed_threshold_mps: 0.4  # only for a ball slower than this; faster balls are for intercept_ball
approach_angle_deg: 30.0       # approach heading from square-on toward along the wall; lower it if it glances the ball away (42 is the most the robot's shape allows)
min_approach_angle_deg: 0.0    # adaptation never squares the approach below this
angle_step_deg: 10.0           # taken off the approach angle after each bump; 0 turns that adaptation off
stand_off_m: 0.3               # lines up this far from the ball first; raise it (below 0.35: navigation keeps a target farther from the ball out of the run-off) if the robot clips the ball lining up
line_up_tolerance_m: 0.04      # at the stand-off spot within this before going in; lower it for a cleaner line
line_up_tolerance_deg: 8.0     # facing the ball within this before going in
creep_speed_mps: 0.4           # last approach speed, dribbler on; lower it if the ball bounces off
min_creep_speed_mps: 0.15      # adaptation never slows the creep below this
hold_before_pull_s: 0.1        # holds the ball this long before pulling, so the dribbler has it
pull_inside_m: 0.03            # done with the ball centre this far inside the field line; raise it to bring the ball further out
pull_overshoot_m: 0.1          # aims the pull this much further out; raise it if the pull stops short
pull_speed_mps: 0.6            # top speed while pulling; lower it if the ball slips out
min_pull_speed_mps: 0.2        # adaptation never slows the pull below this
pull_turn_deg: 30.0            # ends facing along the wall (0) or straight into the field (90); upfield on touch-line walls
slow_down_frac: 0.8            # creep or pull speed times this after a bump or a loss; 1 turns it off
bump_distance_m: 0.06          # the ball pushed this far before the dribbler has it is a bump (frustration)
lost_ball_s: 0.15              # the ball out of the mouth this long while pulling is a loss (frustration)
patience_s: 3.0                # frustrated (and tries the other side) after this long without progress
