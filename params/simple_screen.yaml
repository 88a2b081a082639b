# simple_screen: stand between an opponent and the ball, hugging the opponent.
# Types and bounds: SimpleScreenParams in skills/simple_screen.py. Saved edits apply next frame.

clearance_m: 0.05          # gap kept to the opponent beyond both radii; lower it to screen tighter, raise it to avoid contact
ball_gap_m: 0.2            # never closer to the ball than this, surface to surface: it holds its ground there; lower it to hug the opponent longer
race_margin_s: 0.5         # racing an opponent to the line, takes the point it reaches this long before it; raise it if it arrives late
min_opponent_speed_mps: 0.5  # assumes the opponent comes on at least this fast; raise it against sudden starts
lead_time_s: 0.1           # screens where the opponent will be this much later; raise it against a quick opponent
lead_time_step_s: 0.05     # added to the lead time after each frustration; 0 turns adaptation off
max_lead_time_s: 0.5       # the adapted lead time stays below this
detour_m: 0.12             # goes round an opponent in the way this far from it; raise it if it bumps into it
ball_clearance_m: 0.04     # passes the ball this far from it on the way; raise it if it knocks the ball
ball_lookahead_s: 0.3      # avoids where a rolling ball will be this much later; raise it for faster balls
approach_decel_mps2: 2.0   # brakes for the screen point as if it could only decelerate this hard; lower it if it overshoots
brace_m: 0.1                # leans this far into an opponent pushing against the screen; raise it if it gets shoved back, 0 turns it off
off_line_m: 0.1            # farther than this off the opponent-ball line is not screening
arrive_m: 0.06             # within this of the opponent-ball line is in position (is_finished)
patience_s: 0.8            # frustrated after this long neither screening nor getting closer; lower it to adapt sooner
