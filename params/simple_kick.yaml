# simple_kick: take the ball and kick it into the widest opening of their goal.
# Types and bounds: SimpleKickParams in skills/simple_kick.py. Saved edits apply next frame.

kick_speed_mps: 6.0           # kick speed; raise it to beat the goalie, lower it if shots bounce out
post_margin_m: 0.08           # aims this far inside the posts; raise it if shots hit the posts
post_side_frac: 0.65          # 0.5 aims mid-gap, 1 at the post; raise it against a quick goalie
shadow_margin_m: 0.03         # widens opponents' shadows; raise it if shots clip the goalie
aim_tolerance_deg: 2.0        # kicks within this heading error; lower it for precision, raise it for speed
aim_tolerance_step_deg: 1.0   # added each time aiming takes too long; 0 turns adaptation off
max_aim_tolerance_deg: 6.0    # the tolerance never grows past this
align_timeout_s: 0.8          # frustrated after holding the ball this long without shooting
