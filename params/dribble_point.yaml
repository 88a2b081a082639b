# dribble_point: take the ball and carry it on the dribbler to a point.
# Types and bounds: DribblePointParams in skills/dribble_point.py. Saved edits apply next frame.

carry_speed_mps: 1.2       # top speed with the ball; lower it if the robot loses the ball on the way
min_carry_speed_mps: 0.4   # adaptation never slows the carry below this
slow_down_frac: 0.8        # after losing the ball the carry speed is multiplied by this; 1 turns adaptation off
arrive_distance_m: 0.08    # the ball this close to the point is there; lower it for precise placement
lost_ball_s: 0.15          # the ball out of the mouth this long counts as lost
patience_s: 2.0            # frustrated after this long carrying without progress
