"""The two arms: mink IK, ruckig joint trajectories, and the arm skills built on them."""
