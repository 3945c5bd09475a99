"""What ``--controller`` accepts: the signal controllers, then the bundled agent's modes."""

from __future__ import annotations

from collections.abc import Sequence

from advisors import controller_advisor_names
from advisors.controller import signal_controller_names
from advisors.plugin import is_plugin, plugin_factory
from advisors.registry import EMERGENCY
from client_examples.modes import MODES
from sumo_runtime.errors import InputError


def controller_names() -> list[str]:
    return [*signal_controller_names(), *MODES]  # classical, then RL, then agents


def check_controller(name: str) -> None:
    """Besides ``controller_names``: ``auto``, any advisor with ``+emergency``, and one's own
    (``module:Name``, ``advisors.plugin``), imported and tried here."""
    if is_plugin(name):
        plugin_factory(name.removesuffix(EMERGENCY))
        return
    if name not in controller_names() and name not in controller_advisor_names():
        valid = ", ".join(dict.fromkeys([*controller_names(), *controller_advisor_names()]))
        raise InputError(f"unknown controller {name!r}; valid: {valid}")


def check_weights(
    networks: Sequence[str], controllers: Sequence[str], phases: str = "program"
) -> None:
    """ValueError, before any run starts, for an RL advisor among ``controllers`` that has no
    weights for one of ``networks`` under the phase set ``phases`` (a network that cannot be
    loaded is left to its runs)."""
    from advisors import check_advisor
    from advisors.registry import RL_ADVISORS
    from sumo_runtime.network_model import NetworkError
    from sumo_runtime.sources import resolve_network

    # an advisor with emergency service ("presslight+emergency") needs the advisor's weights
    rl = list(dict.fromkeys(b for c in controllers if (b := c.split("+")[0]) in RL_ADVISORS))
    for n in networks if rl else ():
        try:
            network = resolve_network(n).model(phases)
        except (NetworkError, ValueError):
            continue
        for c in rl:
            check_advisor(c, network)
