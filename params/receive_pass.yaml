# receive_pass: get in the ball's path, face it with the dribbler on, give with it as it arrives.
# Types and bounds: ReceivePassParams in skills/receive_pass.py. Saved edits apply next frame.

pass_speed_mps: 0.8        # a ball coming our way faster than this is a pass; lower it to react to slower passes, raise it if a passer lining up sets it off
slow_ball_speed_mps: 0.3   # a ball slower than this that nobody holds is collected; raise it to go for stopping passes sooner
max_reach_m: 1.5           # moves at most this far from its spot to get in the ball's path; raise it for wild passers
max_backoff_m: 1.5         # meets the ball at most this far behind its spot along the path; raise it if wide passes get past
lead_time_s: 0.15          # aims to be in the ball's path this long before it; raise it if passes get past
lead_time_step_s: 0.1      # added to the lead time after each pass that got past; 0 turns that adaptation off
max_lead_time_s: 0.6       # the adapted lead time stays below this
cushion_start_s: 0.1       # starts giving this much earlier than it needs to be backing off at give_frac when the ball arrives; raise it if the ball still bounces
give_frac: 0.5             # gives back at this fraction of the ball's speed; raise it if the ball bounces off
give_step_frac: 0.1        # added to the give fraction after each bounce; 0 turns that adaptation off
max_give_frac: 0.85        # the adapted give fraction stays below this
miss_distance_m: 0.15      # the ball this far past the mouth, not held, counts as a miss
bounce_speed_mps: 0.4      # the ball leaving the mouth faster than this counts as a bounce
vision_delay_s: 0.035      # targets are led by the robot's velocity times this (what vision shows is this late); 0 turns it off
