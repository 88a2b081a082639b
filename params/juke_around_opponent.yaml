# juke_around_opponent: dribble past a defender standing or sliding between the ball and a target.
# Types and bounds: JukeAroundOpponentParams in skills/juke_around_opponent.py. Saved edits apply next frame.

first_technique: fake          # tried first (fake, arc or spin); the others follow as each one gets frustrated
fake_bias_frac: 0.0            # innate preference for the fake (highest bias is tried next); raise it to favour it
arc_bias_frac: 0.0             # innate preference for the wide arc
spin_bias_frac: 0.0            # innate preference for the spin (shielding the ball with the body)
bias_step_frac: 1.0            # a technique that got frustrated loses this much bias; 0 keeps retrying the same
max_technique_time_s: 3.0      # frustrated when one technique has run this long without getting past (the 2002 value)
block_width_m: 0.3             # an opponent this close to the ball-target line, ahead of the ball, is in the way
carry_speed_mps: 1.6           # speed while dribbling; lower it if the ball comes off the dribbler
min_carry_speed_mps: 0.6       # adaptation never slows the carry below this
slow_down_frac: 0.85           # after losing the ball the carry speed is multiplied by this; 1 turns that off
arc_clearance_m: 0.42          # passes the defender's centre this far to the side; raise it against a defender that reaches
pass_beyond_m: 0.35            # keeps to the side until this far past the defender before turning for the target
fake_offset_m: 0.45            # the fake goes this far to the wrong side; raise it to pull the defender further
fake_distance_m: 0.6           # starts the fake this far before the defender
spin_radius_m: 0.4             # orbits the defender's centre at this radius, body between it and the ball
arrive_distance_m: 0.12        # the ball this close to the target is there
lost_ball_s: 0.2               # the ball out of the mouth this long counts as lost
cross_gap_m: 0.45              # never cuts back across the defender's front closer than this; goes on past the side the ball is on
