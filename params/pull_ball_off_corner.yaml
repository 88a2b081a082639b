# pull_ball_off_corner: go into the corner on its diagonal, take the ball on the dribbler, work it out.
# Types and bounds: PullBallOffCornerParams in skills/pull_ball_off_corner.py. Saved edits apply next frame.

corner_threshold_m: 0.35       # the ball centre this close to two walls is "in the corner"; raise it to take over sooner
ball_speed_threshold_mps: 0.4  # only for a ball slower than this; faster balls are for intercept_ball
stand_off_m: 0.3               # lines up this far out on the diagonal first; raise it (below 0.35: navigation keeps a target farther from the ball out of the run-off) if the robot clips the ball lining up
line_up_tolerance_m: 0.04      # at the stand-off spot within this before going in
line_up_tolerance_deg: 8.0     # facing the ball within this before going in
creep_speed_mps: 0.4           # last approach speed, dribbler on; lower it if the ball bounces off
min_creep_speed_mps: 0.15      # adaptation never slows the creep below this
hold_before_pull_s: 0.1        # holds the ball this long before pulling, so the dribbler has it
pull_inside_m: 0.03            # done with the ball centre this far inside both field lines; raise it to bring the ball further out
pull_overshoot_m: 0.1          # aims the pull this much further out; raise it if the pull stops short
pull_speed_mps: 0.6            # top speed while pulling; lower it if the ball slips out
min_pull_speed_mps: 0.2        # adaptation never slows the pull below this
spin_step_deg: 15.0            # spin technique: turn rate, as degrees ahead of the heading; lower it if the ball slips out spinning
slow_down_frac: 0.8            # creep or pull speed times this after a bump or a loss; 1 turns it off
bump_distance_m: 0.06          # the ball pushed this far before the dribbler has it is a bump (frustration)
lost_ball_s: 0.15              # the ball out of the mouth this long while pulling is a loss (switches technique)
patience_s: 3.0                # frustrated (switches technique) after this long without progress
