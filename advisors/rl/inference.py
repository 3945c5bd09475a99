"""How the RL advisors run their networks: one thread, one forward pass per decision interval.

A decision is one small forward pass; PyTorch's default of one thread per core buys nothing
for it, and two runs on a 2-core machine then fight over the cores (measured in
``benchmarks/rl_inference.py``). The first network an advisor loads sets this process to one
thread, as ``rl_training`` does for training.
"""

from __future__ import annotations

import torch


def one_thread() -> None:
    if torch.get_num_threads() != 1:
        torch.set_num_threads(1)
