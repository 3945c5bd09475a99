"""Warm start by imitation: demonstrations from a classical advisor, behaviour cloning into
the policy before reinforcement learning takes over.

Not in the UniTSA paper, which learns from scratch with far more experience than fits this
project's training budget; cloning MaxPressure's keep/next choices first gives PPO a
sensible policy to improve on instead of a random one.
"""

from __future__ import annotations

import numpy as np
import torch

from advisors import make_advisor

from .junction_env import JunctionEnv


def demonstrations(env: JunctionEnv, expert: str, episodes: int) -> tuple[np.ndarray, np.ndarray]:
    """(observations, actions) of ``expert`` mapped onto the environment's actions."""
    frames, actions = [], []
    for episode in range(episodes):
        frame, _ = env.reset(seed=10_000 + episode)
        advisor = make_advisor(expert)
        done = False
        while not done:
            assert env.sim is not None
            obs = env.sim.observe(env.junction)
            wanted = advisor.decide(obs).phase
            action = 0
            if not obs.in_transition and wanted != obs.current_phase:
                action = 1 if env.action_space.n == 2 else wanted
            frames.append(frame)
            actions.append(action)
            frame, _, done, _, _ = env.step(action)
    env.close()
    return np.stack(frames), np.array(actions)


def clone(
    policy, frames: np.ndarray, actions: np.ndarray, epochs: int = 10, seed: int = 0
) -> float:
    """Fit the policy's action distribution to the demonstrations; returns the final loss."""
    rng = np.random.default_rng(seed)
    optimizer = torch.optim.Adam(policy.parameters(), lr=1e-3)
    obs = torch.as_tensor(frames)
    act = torch.as_tensor(actions)
    loss = torch.tensor(0.0)
    for _ in range(epochs):
        order = rng.permutation(len(act))
        for start in range(0, len(order), 256):
            batch = torch.as_tensor(order[start : start + 256])
            distribution = policy.get_distribution(obs[batch])
            loss = -distribution.log_prob(act[batch]).mean()
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
    return float(loss)
