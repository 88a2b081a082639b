# rotate_around_ball: orbit the ball at a radius until facing a target through it, never touching it.
# Types and bounds: RotateAroundBallParams in skills/rotate_around_ball.py. Saved edits apply next frame.

orbit_radius_m: 0.25         # robot centre to ball centre; raise it if the robot brushes the ball, lower it to kick sooner after
orbit_step_deg: 30.0         # how far ahead round the circle it aims; raise it for a faster, looser orbit
orbit_speed_mps: 1.5         # top speed on the orbit; lower it if the robot drifts off the circle
radius_tolerance_m: 0.03     # finished within this of the radius; lower it for a precise stand-off
facing_tolerance_deg: 4.0    # finished facing the target within this; lower it for precise aims, raise it to finish sooner
touch_clearance_m: 0.01      # robot body this close to the ball counts as touching (frustration); raise it to be stricter
ball_lookahead_s: 0.2        # orbits where a rolling ball will be; raise it for faster balls
patience_s: 1.0              # frustrated (and turns round) after this long without progress; raise it if it turns round too eagerly
progress_deg: 5.0            # angle it must gain within patience_s; lower it for slow orbits
radius_step_m: 0.03          # radius added after touching the ball; 0 turns that adaptation off
