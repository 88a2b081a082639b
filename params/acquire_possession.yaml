# acquire_possession: get the ball however it lies (the 2002 playbook's aggressor skill).
# Runs move_to_ball, intercept_ball or strip_ball of this robot's SkillSet, switching between them.
# Types and bounds: AcquirePossessionParams in skills/acquire_possession.py. Saved edits apply next frame.

fast_ball_speed_mps: 0.5      # a ball faster than this is intercepted, slower ones approached; raise it to approach more
fast_hysteresis_mps: 0.15     # keeps it from flipping between approach and intercept around the threshold
threshold_step_mps: 0.1       # the fast-ball threshold drops this much after a frustrated approach (rises after an intercept); 0 turns it off
min_fast_ball_speed_mps: 0.2  # the adapted threshold stays above this
sub_patience_s: 1.0           # frustrated once the running lower-level skill has been frustrated this long
mode_timeout_s: 4.0           # frustrated after this long in one way of getting the ball without having it
field_margin_m: -0.05         # never drives beyond the field lines by more than this (negative: stays inside) after a ball in play; a slow ball lying out in the run-off is fetched; raise it to chase balls out
switch_hold_s: 1.5            # after a frustration, the other way is forced for this long; 0 turns adaptation off
