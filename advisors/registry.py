"""Advisors by name, as configuration files and the server refer to them."""

from __future__ import annotations

from collections.abc import Callable

from advisors.base import Advisor
from advisors.fixed_time import FixedTime
from advisors.max_pressure import MaxPressure
from advisors.sotl import SOTL
from advisors.webster import Webster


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
ADVISORS: dict[str, Callable[..., Advisor]] = {
    "fixed_time": FixedTime,
    "webster": Webster,
    "sotl": SOTL,
    "max_pressure": MaxPressure,
    "unitsa": _unitsa,
    **{name: _shipped(name) for name in RL_ADVISORS[1:]},
}


def make_advisor(name: str, **params: object) -> Advisor:
    """New advisor ``name`` built with ``params`` (the class's constructor arguments)."""
    try:
        factory = ADVISORS[name]
    except KeyError:
        valid = ", ".join(sorted(ADVISORS))
        raise ValueError(f"unknown advisor {name!r}; valid names: {valid}") from None
    return factory(**params)
