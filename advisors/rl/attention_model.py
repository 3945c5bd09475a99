"""The UniTSA policy network: per-movement embedding, self-attention across movements,
masked mean pooling, then keep/next logits. Shared by training and inference."""

from __future__ import annotations

import torch
from torch import nn

from .junction_matrix import FEATURES, HISTORY

EMBED = 32
HEADS = 4


class MovementAttention(nn.Module):
    """(batch, HISTORY, movements, FEATURES) -> (batch, EMBED)."""

    def __init__(self, embed: int = EMBED, heads: int = HEADS):
        super().__init__()
        self.embed = nn.Sequential(nn.Linear(HISTORY * FEATURES, embed), nn.ReLU())
        self.attention = nn.MultiheadAttention(embed, heads, batch_first=True)
        self.out = nn.Sequential(nn.Linear(embed, embed), nn.ReLU())
        self.features_dim = embed

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        batch, history, movements, features = x.shape
        rows = x.permute(0, 2, 1, 3).reshape(batch, movements, history * features)
        valid = x[:, -1, :, -1] > 0.5  # the newest frame's valid column
        valid = valid | ~valid.any(dim=1, keepdim=True)  # never mask every row
        h = self.embed(rows)
        attended, _ = self.attention(h, h, h, key_padding_mask=~valid)
        h = h + attended
        weights = valid.float().unsqueeze(-1)
        pooled = (h * weights).sum(dim=1) / weights.sum(dim=1)
        return self.out(pooled)


class PolicyHead(nn.Module):
    """What inference needs of the trained policy: features, then action logits."""

    def __init__(self, hidden: int = 64, actions: int = 2):
        super().__init__()
        self.features = MovementAttention()
        self.policy = nn.Sequential(nn.Linear(self.features.features_dim, hidden), nn.Tanh())
        self.action = nn.Linear(hidden, actions)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.action(self.policy(self.features(x)))
