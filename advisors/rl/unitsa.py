"""UniTSA as an advisor: the shipped universal policy, run with plain PyTorch on the CPU.

The action is UniTSA's "keep the current phase or move to the next one" (in program
order, skipping a phase nobody waits for: ``junction_matrix.next_phase``), which is what
makes one model fit every junction layout.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import torch

from advisors.base import Decision, hold_during_transition, phase_label
from sumo_runtime.observation import JunctionObservation

from .attention_model import PolicyHead
from .inference import BatchedPolicy, one_thread, weights_file
from .junction_matrix import MatrixHistory, junction_matrix, next_phase
from .weights_folders import unitsa_weights

STALE_AFTER = 10.0  # seconds between decisions after which the history starts afresh


def load_policy(path: Path) -> PolicyHead:
    """The inference network of ``path``; one copy serves every junction (it is stateless)."""
    path = weights_file(path, "unitsa")
    return _load(str(path.resolve()), path.stat().st_mtime_ns)


@lru_cache(maxsize=8)
def _load(path: str, mtime_ns: int) -> PolicyHead:
    one_thread()
    head = PolicyHead()
    head.load_state_dict(torch.load(path, map_location="cpu", weights_only=True))
    head.eval()
    return head


class UniTSA(BatchedPolicy):
    name = "unitsa"

    def __init__(self, weights: Path | str | None = None):
        self.net = load_policy(Path(weights) if weights else unitsa_weights())
        self.history = MatrixHistory()
        self.frames = np.zeros(0, dtype=np.float32)  # the history with the newest observation
        self.last_time: float | None = None

    def _without_network(self, obs: JunctionObservation) -> Decision | None:
        """The history takes ``obs`` in any case; during a transition the decision is to wait."""
        self.frames = self._remember(obs)
        return hold_during_transition(obs) if obs.in_transition else None

    def _remember(self, obs: JunctionObservation) -> np.ndarray:
        """The junction's frames with ``obs`` as the newest."""
        # the history means the last few decision intervals: a caller that consults the
        # advisor only now and then gets a fresh one, not frames from minutes ago
        if self.last_time is not None and obs.time - self.last_time > STALE_AFTER:
            self.history.reset()
        self.last_time = obs.time
        return self.history.push(junction_matrix(obs))

    def _features(self, obs: JunctionObservation) -> np.ndarray:
        return self.frames

    def _choice(self, obs: JunctionObservation, row: torch.Tensor) -> Decision:
        p_next = float(torch.softmax(row, dim=0)[1])
        current = obs.current_phase
        if p_next > 0.5:
            nxt = next_phase(obs)
            return Decision(nxt, f"UniTSA moves on to {phase_label(nxt)} (p={p_next:.2f})")
        return Decision(current, f"UniTSA keeps {phase_label(current)} (p={1 - p_next:.2f})")

    def reset(self) -> None:
        self.history.reset()
        self.last_time = None
