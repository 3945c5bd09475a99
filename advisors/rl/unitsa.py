"""UniTSA as an advisor: the shipped universal policy, run with plain PyTorch on the CPU.

The action is UniTSA's "keep the current phase or move to the next one" (in program
order), which is what makes one model fit every junction layout.
"""

from __future__ import annotations

from pathlib import Path

import torch

from advisors.base import Decision, hold_during_transition, phase_label
from sumo_runtime.observation import JunctionObservation

from .attention_model import PolicyHead
from .junction_matrix import MatrixHistory, junction_matrix

WEIGHTS = Path(__file__).resolve().parent / "weights"


def load_policy(path: Path) -> PolicyHead:
    if not path.is_file():
        raise FileNotFoundError(
            f"no trained weights at {path}; train them with lalight train --advisor {path.stem}"
        )
    head = PolicyHead()
    head.load_state_dict(torch.load(path, map_location="cpu", weights_only=True))
    head.eval()
    return head


class UniTSA:
    name = "unitsa"

    def __init__(self, weights: Path | None = None):
        self.head = load_policy(weights or WEIGHTS / "unitsa.pt")
        self.history = MatrixHistory()

    def decide(self, obs: JunctionObservation) -> Decision:
        frames = self.history.push(junction_matrix(obs))
        if obs.in_transition:
            return hold_during_transition(obs)
        with torch.inference_mode():
            logits = self.head(torch.from_numpy(frames).unsqueeze(0))[0]
            p_next = float(torch.softmax(logits, dim=0)[1])
        current = obs.current_phase
        if p_next > 0.5:
            nxt = (current + 1) % len(obs.phases)
            return Decision(nxt, f"UniTSA moves on to {phase_label(nxt)} (p={p_next:.2f})")
        return Decision(current, f"UniTSA keeps {phase_label(current)} (p={1 - p_next:.2f})")

    def reset(self) -> None:
        self.history.reset()
