"""Training of the RL advisors with stable-baselines3, one SUMO per worker process."""
