"""Warm start by imitation (DAgger, Ross et al. 2011) before PPO takes over.

Not in the UniTSA paper, which learns from scratch with far more experience than this
project's CPU budget allows (measured here: PPO from scratch, 150k steps, ATT 292-425 s on
four_way against max pressure's 95 s). Plain behaviour cloning of a teacher drifts off the
states the teacher visits; DAgger rolls out a mix of teacher and learner, asks the teacher
what it would have done in every state the learner reached, and clones the growing data set.
The value function is then fitted to the discounted returns of the rollouts, so that PPO's
first updates start from sensible advantages instead of undoing the cloned policy.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field

import numpy as np
import torch

from advisors import make_advisor
from advisors.base import Advisor
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.sources import resolve_network

from .junction_env import JunctionEnv
from .teacher import CyclicPressure

TEACHERS = ("cyclic_pressure",)  # besides every advisor name


def make_teacher(name: str, spec: RunSpec) -> Advisor:
    if name == "cyclic_pressure":
        return CyclicPressure()
    return make_advisor(
        name, resolve_network(spec.network, list(spec.routes)).model(spec.phases, spec.timing)
    )


@dataclass
class Dataset:
    frames: list[np.ndarray] = field(default_factory=list)
    labels: list[int] = field(default_factory=list)
    value_frames: list[np.ndarray] = field(default_factory=list)
    returns: list[float] = field(default_factory=list)


def teacher_action(env: JunctionEnv, teacher: Advisor) -> int | None:
    """The teacher's choice in the env's action space; None while a transition runs."""
    obs = env.obs
    assert obs is not None, "reset the environment first"
    wanted = teacher.decide(obs).phase
    if obs.in_transition:
        return None
    if wanted == obs.current_phase:
        return 0
    return 1 if env.action_space.n == 2 else wanted


def discounted(rewards: list[float], gamma: float) -> list[float]:
    out, running = [0.0] * len(rewards), 0.0
    for k in range(len(rewards) - 1, -1, -1):
        running = rewards[k] + gamma * running
        out[k] = running
    return out


def rollout(
    env: JunctionEnv,
    policy,
    teacher: Advisor,
    beta: float,
    seed: int,
    data: Dataset,
    gamma: float,
) -> float:
    """One episode acting as the teacher with probability ``beta`` per step, else as the
    learner; labels every decidable state with the teacher's action. Returns the share of
    those states where the learner agreed with the teacher."""
    rng = np.random.default_rng(seed)
    frame, _ = env.reset(seed=seed)
    teacher.reset()
    rewards: list[float] = []
    agreed = labelled = 0
    done = False
    while not done:
        label = teacher_action(env, teacher)
        data.value_frames.append(frame)
        if label is None:
            action = 0
        else:
            own, _ = policy.predict(frame, deterministic=True)
            agreed += int(own) == label
            labelled += 1
            data.frames.append(frame)
            data.labels.append(label)
            action = label if rng.random() < beta else int(own)
        frame, reward, done, _, _ = env.step(action)
        rewards.append(float(reward))
    data.returns.extend(discounted(rewards, gamma))
    return agreed / max(labelled, 1)


def clone(policy, data: Dataset, epochs: int, rng: np.random.Generator) -> float:
    """Fit the policy's action distribution to the labelled states; the final loss."""
    optimizer = torch.optim.Adam(policy.parameters(), lr=1e-3)
    obs = torch.as_tensor(np.stack(data.frames))
    act = torch.as_tensor(np.array(data.labels))
    loss = torch.tensor(0.0)
    for _ in range(epochs):
        order = rng.permutation(len(act))
        for start in range(0, len(order), 256):
            batch = torch.as_tensor(order[start : start + 256])
            loss = -policy.get_distribution(obs[batch]).log_prob(act[batch]).mean()
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
    return float(loss.detach())


def fit_value(policy, data: Dataset, epochs: int, rng: np.random.Generator) -> float:
    """Regress the critic on the rollouts' returns; its own feature extractor too when it
    has one, never the actor's."""
    critic = [*policy.mlp_extractor.value_net.parameters(), *policy.value_net.parameters()]
    own_features = policy.vf_features_extractor is not policy.pi_features_extractor
    if own_features:
        critic += list(policy.vf_features_extractor.parameters())
    optimizer = torch.optim.Adam(critic, lr=1e-3)
    obs = torch.as_tensor(np.stack(data.value_frames))
    target = torch.as_tensor(np.array(data.returns, dtype=np.float32))
    loss = torch.tensor(0.0)
    for _ in range(epochs):
        order = rng.permutation(len(target))
        for start in range(0, len(order), 256):
            batch = torch.as_tensor(order[start : start + 256])
            with torch.set_grad_enabled(own_features):
                features = policy.vf_features_extractor(obs[batch])
            values = policy.value_net(policy.mlp_extractor.forward_critic(features)).squeeze(-1)
            loss = torch.nn.functional.mse_loss(values, target[batch])
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
    return float(loss.detach())


def dagger(
    policy,
    env: JunctionEnv,
    teacher_name: str,
    rounds: int = 6,
    episodes: int = 4,
    epochs: int = 4,
    gamma: float = 0.95,
    seed: int = 0,
) -> dict:
    """Round 0 follows the teacher only; round r acts as the teacher with p = 0.5**r."""
    rng = np.random.default_rng(seed)
    teacher = make_teacher(teacher_name, env.run_spec)
    data = Dataset()
    agreement: list[float] = []
    loss = 0.0
    for r in range(rounds):
        beta = 0.5**r
        shares = [
            rollout(env, policy, teacher, beta, 10_000 * (seed + 1) + 100 * r + e, data, gamma)
            for e in range(episodes)
        ]
        agreement.append(round(float(np.mean(shares)), 3))
        loss = clone(policy, data, epochs, rng)
        print(
            f"warm start: round {r + 1}/{rounds}, agreement with {teacher_name} "
            f"{agreement[-1]:.3f}, {len(data.labels):,} labelled states",
            file=sys.stderr,
            flush=True,
        )
    env.close()
    value_loss = fit_value(policy, data, epochs * 3, rng)
    return {
        "teacher": teacher_name,
        "rounds": rounds,
        "episodes_per_round": episodes,
        "labelled_states": len(data.labels),
        "agreement_per_round": agreement,
        "clone_loss": round(loss, 4),
        "value_loss": round(value_loss, 4),
    }
