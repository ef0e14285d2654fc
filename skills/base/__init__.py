"""The mobile base: encoders and IMU, odometry, jerk-limited drive and turn, F/L/R."""
