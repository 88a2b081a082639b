"""The simulator: 2D physics with the ball's height beside it, and its compiled hot paths."""
