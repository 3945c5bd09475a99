"""Reinforcement-learning advisors. Inference is plain PyTorch on the CPU; training (with
stable-baselines3 over SUMO) lives in ``rl_training``."""


def trained_phase_set(record: dict) -> str:
    """The phase set a weights record was trained on; records from before ``--phases`` were
    trained on the programs' phases."""
    return record.get("phases", "program")
