"""IntelliLight, PressLight and AttendLight as advisors: state, action and model shape after
their papers, simplified where a faithful copy would not fit one shared toolkit.

All three read a junction through the same movement rows (padded to 12 movements and 8
phases), so one trained model runs on any junction of up to that size:

- IntelliLight (Wei et al., KDD 2018): per movement queue, occupancy (standing in for the
  vehicle count) and flow, plus the current phase; action keep / next phase; a DQN.
  Simplified: no camera image, no phase gate and no "memory palace" replay; waiting time is
  not observed, so the reward (trainer side) weighs queue, occupancy and switches.
- PressLight (Wei et al., KDD 2019): per movement incoming and outgoing queue plus the current
  phase; action: the phase to show; reward minus the junction's pressure; a DQN. Simplified:
  lanes are not split into segments.
- AttendLight (Oroojlooy et al., NeurIPS 2020): attention over the movements of each phase
  gives phase embeddings; one scorer shared by every phase (the paper's action attention)
  turns each phase's embedding, beside the junction's pooled state, into its logit, so a
  phase is judged by its movements, not by its index; trained by policy gradient (PPO here,
  REINFORCE in the paper). Simplified: the scorer is a small MLP, not an LSTM-fed attention,
  and a junction may have at most 8 phases. (Before, a linear layer over the 8 padded phase
  embeddings gave the logits: each phase index had weights of its own to learn, and within
  its budget it learned no useful policy, ATT 443.5 s on four_way.)
Phases a junction does not have are never shown: PressLight choosing one keeps the current
phase, in training and deployed alike; AttendLight's network gives them no probability.
PressLight and AttendLight choose a phase; like ``advisors.max_pressure``, a chosen phase is held
for a slot of PHASE_SLOT seconds before they choose again, in training and when deployed
(without it, a policy that changes its mind every 5 s spends its time in yellow: from scratch
both gridlocked four_way, ATT over 400 s, within their training budget).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import torch
from torch import nn

from advisors.base import Decision, hold_during_transition, phase_label
from sumo_runtime.errors import InputError
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.observation import JunctionObservation
from sumo_runtime.scenarios import BUNDLED
from sumo_runtime.sources import file_sha256

from . import trained_phase_set
from .inference import BatchedPolicy, one_thread, weights_file
from .junction_matrix import MAX_MOVEMENTS, rows_of
from .weights_folders import network_weights, record_of, said, user_weights, weights_folders

MAX_PHASES = 8
PHASE_SLOT = 10.0  # seconds a chosen phase is held before the policy chooses again


def _current_one_hot(obs: JunctionObservation) -> np.ndarray:
    v = np.zeros(MAX_PHASES, dtype=np.float32)
    v[min(obs.current_phase, MAX_PHASES - 1)] = 1.0
    return v


def _q(value: float) -> float:
    return min(max(value, 0.0) / 20.0, 3.0)


def intellilight_state(obs: JunctionObservation) -> np.ndarray:
    rows = np.zeros((MAX_MOVEMENTS, 3), dtype=np.float32)
    for i, m in enumerate(rows_of(obs)):
        rows[i] = (_q(m.queue), max(m.occupancy, 0.0) / 100.0, min(max(m.flow, 0) / 1800, 3))
    return np.concatenate([rows.ravel(), _current_one_hot(obs)])


def presslight_state(obs: JunctionObservation) -> np.ndarray:
    rows = np.zeros((MAX_MOVEMENTS, 2), dtype=np.float32)
    for i, m in enumerate(rows_of(obs)):
        rows[i] = (_q(m.queue), _q(m.downstream_queue))
    return np.concatenate([rows.ravel(), _current_one_hot(obs)])


ATTEND_FEATURES = 6  # queue, occupancy, flow, sensor ok, lanes, valid
NO_PHASE = -1e9  # the logit of a phase the junction does not have


def attendlight_state(obs: JunctionObservation) -> np.ndarray:
    """(MAX_MOVEMENTS, ATTEND_FEATURES + MAX_PHASES): movement features, then membership of
    the movement in each phase."""
    out = np.zeros((MAX_MOVEMENTS, ATTEND_FEATURES + MAX_PHASES), dtype=np.float32)
    movements = rows_of(obs)
    for i, m in enumerate(movements):
        ok = m.sensor_ok and m.queue >= 0
        out[i, :ATTEND_FEATURES] = (
            _q(m.queue) if ok else 0.0,
            max(m.occupancy, 0.0) / 100.0 if ok else 0.0,
            min(max(m.flow, 0.0) / 1800.0, 3.0) if ok else 0.0,
            1.0 if ok else 0.0,
            len(m.lanes) / 3.0,
            1.0,
        )
        for k, served in enumerate(obs.phases[:MAX_PHASES]):
            out[i, ATTEND_FEATURES + k] = 1.0 if m.movement_id in served else 0.0
    return out


class PhaseAttention(nn.Module):
    """AttendLight's shape: attention over movements, pooled per phase, one shared scorer per
    phase. Output: MAX_PHASES logits (phases the junction lacks at NO_PHASE), then the
    junction's pooled state (``embed`` values, for a critic)."""

    def __init__(self, embed: int = 32):
        super().__init__()
        self.embed = nn.Sequential(nn.Linear(ATTEND_FEATURES, embed), nn.ReLU())
        self.attention = nn.MultiheadAttention(embed, 4, batch_first=True)
        self.score = nn.Sequential(nn.Linear(2 * embed, embed), nn.ReLU(), nn.Linear(embed, 1))
        self.features_dim = MAX_PHASES + embed

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        feats, member = x[..., :ATTEND_FEATURES], x[..., ATTEND_FEATURES:]
        valid = feats[..., -1] > 0.5
        valid = valid | ~valid.any(dim=1, keepdim=True)
        h = self.embed(feats)
        attended, _ = self.attention(h, h, h, key_padding_mask=~valid)
        h = h + attended  # (batch, movements, embed)
        weights = member / member.sum(dim=1, keepdim=True).clamp(min=1.0)
        phases = torch.einsum("bmp,bme->bpe", weights, h)  # mean over each phase's movements
        mask = valid.float().unsqueeze(-1)
        state = (h * mask).sum(dim=1) / mask.sum(dim=1)  # (batch, embed)
        both = torch.cat([phases, state.unsqueeze(1).expand_as(phases)], dim=-1)
        logits = self.score(both).squeeze(-1)
        logits = logits.masked_fill(member.sum(dim=1) < 0.5, NO_PHASE)
        return torch.cat([logits, state], dim=-1)


class PhaseLogits(nn.Module):
    """AttendLight at inference: the phase logits of ``PhaseAttention``."""

    def __init__(self):
        super().__init__()
        self.attention = PhaseAttention()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.attention(x)[..., :MAX_PHASES]


def next_in_program(obs: JunctionObservation) -> int:
    """IntelliLight's "next": the following phase in program order (UniTSA's own "next" skips
    subset phases and phases nobody waits for, see ``junction_matrix.next_phase``)."""
    return (obs.current_phase + 1) % len(obs.phases)


def mlp(inputs: int, outputs: int, activation: type[nn.Module], hidden: int = 64) -> nn.Sequential:
    return nn.Sequential(
        nn.Linear(inputs, hidden),
        activation(),
        nn.Linear(hidden, hidden),
        activation(),
        nn.Linear(hidden, outputs),
    )


class ShippedPolicy(BatchedPolicy):
    """A trained network plus how it reads a junction and what its action means.

    ``network``: the network it runs on, whose shipped weights it loads (each baseline is
    trained where it runs); ``weights``: a weights file instead.
    """

    def __init__(
        self, name: str, weights: Path | str | None = None, network: NetworkModel | None = None
    ):
        self.name = name
        if network is not None:
            widest = max(len(j.phases) for j in network.junctions.values())
            if widest > MAX_PHASES:
                raise InputError(
                    f"{name} chooses among at most {MAX_PHASES} phases; a light of "
                    f"{network.name!r} has {widest} (with --phases pairs, use --phases program)"
                )
        if weights:
            path = weights_file(Path(weights), name)
        elif network is not None:
            path = shipped_weights(name, network)
        else:
            raise InputError(f"{name} is trained per network: give the network it runs on")
        # one copy for every junction (the network is stateless), so they share a batch
        self.net = _load(name, str(path.resolve()), path.stat().st_mtime_ns)

    def _without_network(self, obs: JunctionObservation) -> Decision | None:
        """The decision when the network has nothing to say (a transition, the slot)."""
        if obs.in_transition:
            return hold_during_transition(obs)
        current = obs.current_phase
        if ACTIONS[self.name] != "keep_next" and obs.phase_age < PHASE_SLOT:
            return Decision(current, f"{self.name} holds {phase_label(current)} for its slot")
        return None

    def _features(self, obs: JunctionObservation) -> np.ndarray:
        return STATES[self.name](obs)

    def _choice(self, obs: JunctionObservation, scores: torch.Tensor) -> Decision:
        current, n = obs.current_phase, len(obs.phases)
        choosing = ACTIONS[self.name] != "keep_next"
        if not choosing:
            move = bool(scores[1] > scores[0])
            target = next_in_program(obs) if move else current
            return Decision(
                target, f"{self.name}: {'next' if move else 'keep'} -> {phase_label(target)}"
            )
        target = int(torch.argmax(scores))
        if target >= n:  # a phase the junction lacks means keep, as in training
            return Decision(current, f"{self.name} keeps {phase_label(current)}")
        return Decision(target, f"{self.name} picks {phase_label(target)}")

    def reset(self) -> None:
        """Stateless between decisions."""


def shipped_weights(name: str, network: NetworkModel) -> Path:
    """The weights of baseline ``name`` for ``network``: in the first weights folder (the
    user's, then the package's: ``weights_folders``) that holds weights trained on that very
    network file (the record's ``net_sha256``) for its phase set. ValueError naming the
    networks it has weights for and the command that trains it."""
    found = network_weights(name, network.name)
    where = network.name if network.name in BUNDLED else f"<{network.name}'s .sumocfg>"
    train = f"lalight train --advisor {name} --network {where}"
    if not found:
        have = sorted({p.parent.name for f in weights_folders() for p in f.glob(f"*/{name}.pt")})
        shipped = f"has weights for {', '.join(have)}" if have else "has weights for no network yet"
        raise InputError(
            f"{name} has no weights for network {network.name!r}: it is trained per network, "
            f"and {shipped}; train it for {network.name!r} with {train}"
        )
    sha = file_sha256(network.path)
    same_file = [p for p in found if record_of(p).get("net_sha256") == sha]
    if not same_file:
        raise InputError(
            f"{name}'s weights for {network.name!r} ({', '.join(map(str, found))}) were trained "
            f"on another network of that name, not on {network.path}: give this network a file "
            f"name of its own and train it with lalight train --advisor {name} --network <that "
            ".sumocfg>"
        )
    wanted = network.phase_set
    for path in same_file:
        if trained_phase_set(record_of(path)) == wanted:
            return said(path)
    trained = trained_phase_set(record_of(same_file[0]))
    raise InputError(
        f"{name}'s weights for {network.name!r} choose among the {trained!r} phase set, "
        f"not {wanted!r}: run it with --phases {trained}, or train weights of your own with "
        f"{train} --phases {wanted} (they go to {user_weights() / network.name})"
    )


@lru_cache(maxsize=8)
def _load(name: str, path: str, mtime_ns: int) -> nn.Module:
    one_thread()
    net = build_network(name)
    net.load_state_dict(torch.load(path, map_location="cpu", weights_only=True))
    net.eval()
    return net


STATES = {
    "intellilight": intellilight_state,
    "presslight": presslight_state,
    "attendlight": attendlight_state,
}
ACTIONS = {"intellilight": "keep_next", "presslight": "choose", "attendlight": "choose"}
STATE_SIZES = {
    "intellilight": MAX_MOVEMENTS * 3 + MAX_PHASES,
    "presslight": MAX_MOVEMENTS * 2 + MAX_PHASES,
}


def action_count(name: str) -> int:
    return 2 if ACTIONS[name] == "keep_next" else MAX_PHASES


def build_network(name: str) -> nn.Module:
    """The inference network; the trainer exports SB3's weights into exactly this shape."""
    if name == "attendlight":
        return PhaseLogits()
    return mlp(STATE_SIZES[name], action_count(name), nn.ReLU)
