"""Reinforcement-learning advisors. Inference is plain PyTorch on the CPU; training (with
stable-baselines3 over SUMO) lives in ``rl_training``."""
