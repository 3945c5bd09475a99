"""UniTSA as an advisor: the shipped universal policy, run with plain PyTorch on the CPU.

The action is UniTSA's "keep the current phase or move to the next one" (in program
order), which is what makes one model fit every junction layout.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import numpy as np
import torch

from advisors.base import Decision, hold_during_transition, phase_label
from sumo_runtime.observation import JunctionObservation

from .attention_model import PolicyHead
from .inference import one_thread
from .junction_matrix import MatrixHistory, junction_matrix, next_phase

WEIGHTS = Path(__file__).resolve().parent / "weights"
STALE_AFTER = 10.0  # seconds between decisions after which the history starts afresh


def load_policy(path: Path) -> PolicyHead:
    """The inference network of ``path``; one copy serves every junction (it is stateless)."""
    if not path.is_file():
        raise FileNotFoundError(
            f"no trained weights at {path}; train them with lalight train --advisor {path.stem}"
        )
    return _load(str(path.resolve()), path.stat().st_mtime_ns)


@lru_cache(maxsize=8)
def _load(path: str, mtime_ns: int) -> PolicyHead:
    one_thread()
    head = PolicyHead()
    head.load_state_dict(torch.load(path, map_location="cpu", weights_only=True))
    head.eval()
    return head


class UniTSA:
    name = "unitsa"

    def __init__(self, weights: Path | str | None = None):
        self.head = load_policy(Path(weights) if weights else WEIGHTS / "unitsa.pt")
        self.history = MatrixHistory()
        self.last_time: float | None = None

    def decide(self, obs: JunctionObservation) -> Decision:
        return UniTSA.decide_all([self], [obs])[0]

    @staticmethod
    def decide_all(
        advisors: Sequence[UniTSA], observations: Sequence[JunctionObservation]
    ) -> list[Decision]:
        """Each advisor's decision on its observation, with one forward pass for all the
        junctions that share a network (a decision interval of a whole map)."""
        decisions: list[Decision | None] = []
        batches: dict[int, tuple[PolicyHead, list[int], list[np.ndarray]]] = {}
        for k, (advisor, obs) in enumerate(zip(advisors, observations, strict=True)):
            frames = advisor._remember(obs)
            if obs.in_transition:
                decisions.append(hold_during_transition(obs))
                continue
            decisions.append(None)
            _, rows, stacked = batches.setdefault(id(advisor.head), (advisor.head, [], []))
            rows.append(k)
            stacked.append(frames)
        with torch.inference_mode():
            for head, rows, stacked in batches.values():
                logits = head(torch.from_numpy(np.stack(stacked)))
                p_next = torch.softmax(logits, dim=1)[:, 1].tolist()
                for k, p in zip(rows, p_next, strict=True):
                    decisions[k] = advisors[k]._choice(observations[k], p)
        return decisions  # type: ignore[return-value]

    def _remember(self, obs: JunctionObservation) -> np.ndarray:
        """The junction's frames with ``obs`` as the newest."""
        # the history means the last few decision intervals: a caller that consults the
        # advisor only now and then gets a fresh one, not frames from minutes ago
        if self.last_time is not None and obs.time - self.last_time > STALE_AFTER:
            self.history.reset()
        self.last_time = obs.time
        return self.history.push(junction_matrix(obs))

    @staticmethod
    def _choice(obs: JunctionObservation, p_next: float) -> Decision:
        current = obs.current_phase
        if p_next > 0.5:
            nxt = next_phase(obs)
            return Decision(nxt, f"UniTSA moves on to {phase_label(nxt)} (p={p_next:.2f})")
        return Decision(current, f"UniTSA keeps {phase_label(current)} (p={1 - p_next:.2f})")

    def reset(self) -> None:
        self.history.reset()
        self.last_time = None
