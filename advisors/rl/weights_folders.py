"""Where the RL advisors' weights are: the user's folder first, then the package's.

``lalight train`` without ``--out`` writes to the user's folder, never into the package, so a
training can neither replace the weights the package ships nor leave its resume files there.
A run takes, per advisor and network, the first folder whose weights were trained on that very
network file (the record's ``net_sha256``): weights trained on a copy of a map under a bundled
name leave the bundled map's own weights in use. No PyTorch here (the server lists advisors
without it)."""

from __future__ import annotations

import json
import logging
import os
from functools import cache
from pathlib import Path

SHIPPED = Path(__file__).resolve().parent / "weights"
USER_ENV = "LALIGHT_WEIGHTS"
log = logging.getLogger("lalight.advisors")


def user_weights() -> Path:
    """``$LALIGHT_WEIGHTS``, else ``$XDG_DATA_HOME/lalight/weights`` (by default
    ``~/.local/share/lalight/weights``)."""
    if os.environ.get(USER_ENV):
        return Path(os.environ[USER_ENV]).expanduser()
    data = os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share"
    return Path(data) / "lalight" / "weights"


def weights_folders() -> list[Path]:
    """The folders searched, in order: the user's, the package's."""
    return [user_weights(), SHIPPED]


def network_weights(name: str, network: str) -> list[Path]:
    """Per-network advisor ``name``'s weights for the network named ``network``, in the
    order searched (those that exist)."""
    return [p for f in weights_folders() if (p := f / network / f"{name}.pt").is_file()]


def record_of(weights: Path) -> dict:
    """The record beside ``weights`` (empty when it has none or it cannot be read)."""
    try:
        return json.loads(weights.with_suffix(".json").read_text())
    except (OSError, ValueError):
        return {}


def unitsa_weights() -> Path:
    """UniTSA's one model: the user's when there is one, else the package's."""
    user = user_weights() / "unitsa.pt"
    return said(user) if user.is_file() else SHIPPED / "unitsa.pt"


def said(weights: Path) -> Path:
    """``weights``, told once on the log when they are the user's and not the package's: a
    run's figures then come from a model the package does not ship."""
    if not weights.is_relative_to(SHIPPED):
        _tell(str(weights))
    return weights


@cache
def _tell(weights: str) -> None:
    log.warning("using your own weights %s, not the package's", weights)
