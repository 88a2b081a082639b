# mark: shadow an opponent to deny it a pass (runs simple_screen at its own distance).
# Types and bounds: MarkParams in skills/mark.py. Saved edits apply next frame.

mark_distance_m: 0.45      # stays this far from the opponent's centre, toward the ball; lower it to deny short passes, raise it to read long ones
min_mark_distance_m: 0.22  # tightening never brings it closer than this (0.18 is touching)
tighten_frac: 0.8          # the marking distance is multiplied by this after each frustration; 1 turns adaptation off
separation_m: 0.3          # this much further from the opponent than the marking distance is separated
patience_s: 1.0            # frustrated after being separated this long; lower it to tighten sooner
pass_speed_mps: 0.8        # a ball this fast toward the opponent is a pass; lower it to react to soft passes
pass_lane_m: 0.6           # a ball path this close to the opponent counts as a pass to it; raise it for wide passes
block_margin_m: 0.1        # blocks at least this far in front of the opponent, beyond both radii
max_lead_s: 1.0            # the lane for a running opponent widens by its pace (its top speed over this long) times the ball's time to it, up to this long; 0 turns that off
block_lead_s: 0.1          # on a pass, blocks at a point of its path it covers this long before the ball (else it lunges); raise it if the ball beats it
cover_m: 0.06              # a pass this close to the robot's centre is blocked by its body; lower it for a surer, later block
lunge_m: 0.2               # late for the block, aims this far past the pass's path so it crosses it moving; 0 brakes onto the path
