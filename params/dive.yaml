# dive: goalie throws itself at a fast shot, where the ball will cross its line.
# Types and bounds: DiveParams in skills/dive.py. Saved edits apply next frame.

min_shot_speed_mps: 0.6     # a ball this fast toward our goal is a shot; lower it to react earlier, raise it if it dives at rollers
post_margin_m: 0.15         # also dives at balls this far outside the posts; raise it if shots sneak in off the post
lead_time_s: 0.03           # wants to be in place this long before the ball; raise it if the ball beats the robot
cover_m: 0.06               # a ball path this close to the centre is covered by the body; lower it for a surer, later block
set_on_ball_line: true      # before the shot, stands on the line from the ball to the goal middle; false stays where it was put
path_samples_count: 12      # points tried along the ball's path by the path technique; more is finer, slower
wall_margin_m: 0.03         # keeps the centre this far inside the defense area; raise it if the robot leaves it
