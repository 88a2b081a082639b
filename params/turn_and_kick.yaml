# turn_and_kick: take the ball on the dribbler straight on, spin about it to face the target, kick.
# Types and bounds: TurnAndKickParams in skills/turn_and_kick.py. Saved edits apply next frame.

kick_speed_mps: 4.0            # kick speed; raise it for shots, lower it for passes a teammate can take
rolling_ball_speed_mps: 0.5    # a ball faster than this is intercepted (intercept_ball) before the turn; raise it to collect more balls straight on
approach_speed_mps: 0.6        # last 0.4 m to the ball; lower it if the ball bounces off the mouth
turn_speed_radps: 4.0          # turn rate about the ball while holding it; lower it if the ball slips out
min_turn_speed_radps: 1.0      # adaptation never slows the turn below this
slow_down_frac: 0.8            # after a drop or a wide kick the turn rate (and a wide kick's tolerance) is multiplied by this; 1 turns it off
kick_tolerance_deg: 2.0        # kicks within this heading error; lower it for precision, raise it for speed
min_kick_tolerance_deg: 0.8    # adaptation never tightens the tolerance below this
max_kick_tolerance_deg: 6.0    # adaptation never loosens the tolerance past this
kick_tolerance_step_deg: 1.0   # added each time aiming takes too long; 0 turns that adaptation off
settle_speed_radps: 1.0        # kicks only when turning slower than this; lower it if kicks leave sideways
align_timeout_s: 2.0           # frustrated after holding the ball this long without a kick
lost_ball_s: 0.1               # the ball out of the mouth this long while turning is a drop
miss_angle_deg: 5.0            # a kick leaving this far off the target line went wide (frustration)
check_distance_m: 0.3          # the kick's direction is judged once the ball has gone this far
