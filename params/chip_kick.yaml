# chip_kick: chip the ball over a robot in the way so that it comes down near a target.
# Types and bounds: ChipKickParams in skills/chip_kick.py. Saved edits apply next frame.

height_margin_m: 0.03          # the ball passes this much above a robot's top; raise it if chips clip the blocker
height_margin_step_m: 0.03     # added after a chip that hit the blocker or came down short of it; 0 turns it off
max_height_margin_m: 0.2       # the adapted margin never grows past this
edge_margin_m: 0.03            # counts the blocker this much wider than it is
block_width_m: 0.25            # an opponent this close to the line from the ball to the target is in the way
landing_tolerance_m: 0.4       # coming down this close to the target is a success (finished)
aim_tolerance_deg: 1.5         # chips once the heading is this close to the target
aim_timeout_s: 1.0             # frustrated after holding the ball this long without chipping
settle_speed_mps: 0.15         # chips only once the robot moves slower than this (its speed adds to the ball's)
pull_back_m: 0.35              # a blocker too close to clear: pull the ball back this far first (x1.5 if twice is not enough)
