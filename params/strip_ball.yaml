# strip_ball: take the ball off an opponent that holds it on its dribbler.
# Types and bounds: StripBallParams in skills/strip_ball.py. Saved edits apply next frame.

approach_angle_deg: 40.0       # attacks this far off head-on into the holder's mouth; raise it to come more from the side
approach_angle_step_deg: 5.0  # added to the angle (and the side flipped) after each frustrated attack; 0 only flips sides
max_approach_angle_deg: 50.0   # the angle never grows past this (then it starts again from the param's value)
standoff_m: 0.28               # waits this far from the ball before attacking; raise it if it bumps the holder on the way in
approach_tolerance_m: 0.08     # this close to the standoff point, it attacks; raise it against a moving holder
settle_speed_mps: 0.3          # attacks only once this slow relative to the holder; raise it for a quicker but rougher attack
keep_off_m: 0.26               # goes round the holder this far from its centre; raise it if it clips the holder
approach_speed_mps: 2.5        # top speed relative to the holder on the way in; lower it if it overshoots the standoff
brake_frac: 0.5                # plans to brake with this share of the rated deceleration; lower it if it bumps a holder coming at it
attack_speed_mps: 0.6          # speed of the poke; raise it to break the hold harder, lower it if the ball flies off
mouth_offset_m: 0.03           # shifts the mouth toward where the ball squeezes out; raise it if the ball escapes past the mouth
push_through_m: 0.05           # drives the mouth this far past the ball; raise it if the hold does not break
grab_distance_m: 0.5           # a loose ball this close is grabbed head-on, farther ones intercepted; lower it if it fumbles
grab_lookahead_s: 0.3          # grabs where a loose ball will be this much later; raise it if it trails a rolling ball
escape_speed_mps: 1.8          # carries the ball away at this speed; keep it above the opponent's speed
escape_distance_m: 0.6         # carries the ball this far from the holder before turning for home
turn_distance_m: 0.3           # only turns its back to the opponent once this far from it
secure_distance_m: 0.25        # the ball this far from every opponent's mouth is secured (finished)
attack_timeout_s: 0.8          # frustrated when the opponent still holds the ball this long into an attack
approach_patience_s: 2.5       # frustrated after this long approaching without getting 5 cm closer
