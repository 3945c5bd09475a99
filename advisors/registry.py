"""Advisors by name, as configuration files and the server refer to them."""

from __future__ import annotations

from collections.abc import Callable

from advisors.base import Advisor
from advisors.fixed_time import FixedTime
from advisors.max_pressure import MaxPressure
from advisors.sotl import SOTL
from advisors.webster import Webster
from sumo_runtime.network_model import NetworkModel


# the RL advisors import PyTorch, so only when one is asked for
def _unitsa(**params: object) -> Advisor:
    from advisors.rl.unitsa import UniTSA

    return UniTSA(**params)  # type: ignore[arg-type]


def _shipped(name: str) -> Callable[..., Advisor]:
    def build(**params: object) -> Advisor:
        from advisors.rl.baseline_models import ShippedPolicy

        return ShippedPolicy(name, **params)  # type: ignore[arg-type]

    return build


RL_ADVISORS = ("unitsa", "intellilight", "presslight", "attendlight")
# trained on the network they run on (UniTSA is one model for every layout)
PER_NETWORK = RL_ADVISORS[1:]
ADVISORS: dict[str, Callable[..., Advisor]] = {
    "fixed_time": FixedTime,
    "webster": Webster,
    "sotl": SOTL,
    "max_pressure": MaxPressure,
    "unitsa": _unitsa,
    **{name: _shipped(name) for name in PER_NETWORK},
}


def make_advisor(name: str, network: NetworkModel | None = None, **params: object) -> Advisor:
    """New advisor ``name`` for a junction of ``network`` (a per-network advisor loads the
    weights trained on it) built with ``params`` (the class's constructor arguments)."""
    try:
        factory = ADVISORS[name]
    except KeyError:
        valid = ", ".join(sorted(ADVISORS))
        raise ValueError(f"unknown advisor {name!r}; valid names: {valid}") from None
    if name in PER_NETWORK:
        params["network"] = network
    return factory(**params)


def check_advisor(name: str, network: NetworkModel) -> None:
    """ValueError when advisor ``name`` has no weights to run with on ``network`` (the
    message says which exist and how to train them)."""
    if name == "unitsa":
        from advisors.rl.inference import weights_file
        from advisors.rl.unitsa import WEIGHTS

        weights_file(WEIGHTS / "unitsa.pt", name)
    elif name in PER_NETWORK:
        from advisors.rl.baseline_models import shipped_weights

        shipped_weights(name, network)
