"""How the RL advisors run their networks: one thread, one forward pass per decision interval.

A decision is one small forward pass; PyTorch's default of one thread per core buys nothing
for it, and two runs on a 2-core machine then fight over the cores (measured in
``benchmarks/rl_inference.py``). The first network an advisor loads sets this process to one
thread, as ``rl_training`` does for training.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
from torch import nn

from advisors.base import Decision
from sumo_runtime.errors import InputError
from sumo_runtime.observation import JunctionObservation


def weights_file(path: Path, advisor: str) -> Path:
    """``path`` if it is a file; ValueError naming the command that trains ``advisor``."""
    if not path.is_file():
        raise InputError(
            f"no trained weights at {path}; train them with lalight train --advisor {advisor}"
        )
    return path


def one_thread() -> None:
    if torch.get_num_threads() != 1:
        torch.set_num_threads(1)


class BatchedPolicy:
    """An RL advisor whose network (``net``, one per weights file) decides every junction of
    a decision interval in one forward pass (``decide_all``, as the whole-run controller
    calls it). A subclass says what it decides without the network, what the network reads,
    and what an output row means."""

    net: nn.Module

    def _without_network(self, obs: JunctionObservation) -> Decision | None:
        raise NotImplementedError

    def _features(self, obs: JunctionObservation) -> np.ndarray:
        raise NotImplementedError

    def _choice(self, obs: JunctionObservation, row: torch.Tensor) -> Decision:
        raise NotImplementedError

    def decide(self, obs: JunctionObservation) -> Decision:
        return self.decide_all([self], [obs])[0]

    @staticmethod
    def decide_all(
        advisors: Sequence[BatchedPolicy], observations: Sequence[JunctionObservation]
    ) -> list[Decision]:
        """Each advisor's decision on its observation; ``_without_network`` is asked first,
        for every advisor, then one forward pass per network serves the others."""
        decisions: list[Decision | None] = []
        batches: dict[int, tuple[nn.Module, list[int], list[np.ndarray]]] = {}
        for k, (advisor, obs) in enumerate(zip(advisors, observations, strict=True)):
            decisions.append(advisor._without_network(obs))
            if decisions[-1] is None:
                _, rows, inputs = batches.setdefault(id(advisor.net), (advisor.net, [], []))
                rows.append(k)
                inputs.append(advisor._features(obs))
        with torch.inference_mode():
            for net, rows, inputs in batches.values():
                outputs = net(torch.from_numpy(np.stack(inputs)))
                for k, row in zip(rows, outputs, strict=True):
                    decisions[k] = advisors[k]._choice(observations[k], row)
        return decisions  # type: ignore[return-value]
