"""robot_model package."""
