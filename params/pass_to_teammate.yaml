# pass_to_teammate: take the ball and kick it to a teammate running receive_pass.
# Types and bounds: PassToTeammateParams in skills/pass_to_teammate.py. Saved edits apply next frame.

arrive_speed_mps: 1.5          # the kick is sized so the ball reaches the receiver this fast; lower it for a softer pass
arrive_speed_step_mps: 0.3     # added after a pass that stopped short, taken off after one that got past; 0 turns it off
min_arrive_speed_mps: 0.6      # the adapted arrival speed stays above this
max_arrive_speed_mps: 3.0      # and below this
min_kick_speed_mps: 1.0        # never kicks softer than this
aim_tolerance_deg: 1.5         # kicks once the heading is this close to the receiver; lower it for long passes
aim_tolerance_step_deg: 0.5    # added each time aiming takes too long
max_aim_tolerance_deg: 4.0     # the tolerance never grows past this
aim_timeout_s: 1.0             # frustrated after holding the ball this long without passing
settle_speed_mps: 0.15         # kicks only once the robot moves slower than this (its speed adds to the ball's)
receiver_moving_mps: 0.3       # a receiver faster than this is still going to its spot: aim at where it is heading
short_margin_m: 0.3            # a pass that stops this far short of the receiver's mouth was too soft (frustrates, passes harder)
near_wall_m: 0.8               # a receiver this close to a wall (centre to wall) gets a softer pass
near_wall_arrive_speed_mps: 1.0  # the most such a pass arrives with; a ball bounced off the mouth there runs into the wall
