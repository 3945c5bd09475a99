"""``lalight train``: PPO with stable-baselines3 over vectorised SUMO environments.

Every environment runs in its own process (libsumo holds one simulation per process). The
trained policy is exported as a small state dict that ``advisors.rl`` loads with PyTorch
alone, together with a JSON record of the command, seed, steps and wall time.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import torch
from gymnasium import spaces
from stable_baselines3 import DQN, PPO
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv
from torch import nn

from advisors.rl.attention_model import MovementAttention, PolicyHead
from advisors.rl.baseline_models import PhaseAttention, build_network
from advisors.rl.unitsa import WEIGHTS

from .encodings import BaselineEncoding, UniTSAEncoding
from .imitation import clone, demonstrations
from .junction_env import JunctionEnv

TRAINABLE = ("unitsa", "intellilight", "presslight", "attendlight")


class UniTSAExtractor(BaseFeaturesExtractor):
    def __init__(self, observation_space: spaces.Box):
        net = MovementAttention()
        super().__init__(observation_space, net.features_dim)
        self.net = net

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.net(observations)


class AttendLightExtractor(BaseFeaturesExtractor):
    def __init__(self, observation_space: spaces.Box):
        net = PhaseAttention()
        super().__init__(observation_space, net.features_dim)
        self.net = net

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.net(observations)


def _make_env(rank: int, seed: int, network: str, advisor: str):
    def build() -> JunctionEnv:
        encoding = UniTSAEncoding() if advisor == "unitsa" else BaselineEncoding(advisor)
        return JunctionEnv(network=network, seed=seed * 1000 + rank, encoding=encoding)

    return build


def _model(advisor: str, vec, seed: int, tensorboard: str | None, fine_tune: bool = False):
    common = {"seed": seed, "device": "cpu", "tensorboard_log": tensorboard, "verbose": 0}
    if advisor in ("intellilight", "presslight"):  # both papers train a deep Q-network
        return DQN(
            "MlpPolicy",
            vec,
            policy_kwargs={"net_arch": [64, 64]},
            learning_rate=5e-4,
            buffer_size=50_000,
            learning_starts=1_000,
            batch_size=64,
            gamma=0.95,
            train_freq=4,
            target_update_interval=1_000,
            exploration_fraction=0.3,
            exploration_final_eps=0.02,
            **common,
        )
    extractor = UniTSAExtractor if advisor == "unitsa" else AttendLightExtractor
    return PPO(
        "MlpPolicy",
        vec,
        policy_kwargs={
            "features_extractor_class": extractor,
            "net_arch": {"pi": [64], "vf": [64]},
            "activation_fn": nn.Tanh,
        },
        n_steps=512,
        batch_size=256,
        n_epochs=5,
        # after cloning, small careful steps keep PPO from undoing the warm start
        learning_rate=1e-4 if fine_tune else 3e-4,
        clip_range=0.1 if fine_tune else 0.2,
        gamma=0.95,
        ent_coef=0.0 if fine_tune else 0.01,
        **common,
    )


def export_policy(advisor: str, model, path: Path) -> None:
    """Copy the parts of the SB3 policy that act into the inference network."""
    policy = model.policy
    if advisor == "unitsa":
        net = PolicyHead()
        net.features.load_state_dict(policy.features_extractor.net.state_dict())
        net.policy[0].load_state_dict(policy.mlp_extractor.policy_net[0].state_dict())
        net.action.load_state_dict(policy.action_net.state_dict())
    elif advisor == "attendlight":
        net = build_network(advisor)
        net[0].load_state_dict(policy.features_extractor.net.state_dict())
        net[1][0].load_state_dict(policy.mlp_extractor.policy_net[0].state_dict())
        net[2].load_state_dict(policy.action_net.state_dict())
    else:
        net = build_network(advisor)
        net.load_state_dict(policy.q_net.q_net.state_dict())
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(net.state_dict(), path)


def train(
    advisor: str,
    steps: int,
    jobs: int,
    seed: int,
    network: str = "four_way",
    out_dir: Path = WEIGHTS,
    tensorboard: str | None = None,
    imitate: str | None = None,
    imitate_episodes: int = 12,
) -> dict:
    if advisor not in TRAINABLE:
        raise ValueError(f"unknown advisor {advisor!r} to train; valid: {', '.join(TRAINABLE)}")
    if steps < 1 or jobs < 1:
        raise ValueError("steps and jobs must be at least 1")
    torch.manual_seed(seed)
    # the environments already keep the cores busy: more torch threads only contend
    torch.set_num_threads(1)
    envs = [_make_env(k, seed, network, advisor) for k in range(jobs)]
    vec = SubprocVecEnv(envs, start_method="spawn") if jobs > 1 else DummyVecEnv(envs)
    model = _model(advisor, vec, seed, tensorboard, fine_tune=bool(imitate))
    cloned_loss = None
    if imitate:
        if not isinstance(model, PPO):
            raise ValueError("imitation warm start is for the policy-gradient advisors")
        frames, actions = demonstrations(
            _make_env(99, seed, network, advisor)(), imitate, imitate_episodes
        )
        cloned_loss = clone(model.policy, frames, actions, seed=seed)
    started = time.perf_counter()
    model.learn(total_timesteps=steps, progress_bar=False)
    wall = time.perf_counter() - started
    vec.close()
    weights = out_dir / f"{advisor}.pt"
    export_policy(advisor, model, weights)
    record = {
        "advisor": advisor,
        "command": " ".join(["lalight", "train", *sys.argv[2:]]) if len(sys.argv) > 1 else "",
        "network": network,
        "seed": seed,
        "steps": steps,
        "jobs": jobs,
        "wall_seconds": round(wall, 1),
        "weights_bytes": weights.stat().st_size,
        "algorithm": type(model).__name__ + " (stable-baselines3), 5 s decisions",
        "warm_start": (
            f"behaviour cloning of {imitate} over {imitate_episodes} episodes "
            f"(final loss {cloned_loss:.3f})"
            if imitate
            else None
        ),
    }
    (out_dir / f"{advisor}.json").write_text(json.dumps(record, indent=1))
    return record
