"""Advisors by name, as configuration files and the server refer to them."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path

from advisors.base import Advisor
from advisors.calibration import AUTO, resolve
from advisors.emergency_service import EmergencyAware
from advisors.fixed_time import FixedTime
from advisors.max_pressure import MaxPressure
from advisors.max_wave import MaxWave
from advisors.plugin import is_plugin, plugin_factory
from advisors.rl import trained_phase_set
from advisors.rl.weights_folders import network_weights, unitsa_weights
from advisors.sotl import SOTL
from advisors.webster import Webster
from sumo_runtime.errors import InputError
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
    "max_wave": MaxWave,
    "unitsa": _unitsa,
    **{name: _shipped(name) for name in PER_NETWORK},
}


EMERGENCY = "+emergency"  # <advisor>+emergency: that advisor with emergency service


def advisor_names() -> list[str]:
    """What an auxiliary decision can name: the advisors, then ``auto``."""
    return [*ADVISORS, AUTO]


def usable_advisor_names(network: str, phases: str = "program") -> list[str]:
    """``advisor_names`` less the per-network advisors with no weights (the user's or the
    package's) for the network named ``network`` and its phase set ``phases``. Told without
    PyTorch (the server lists these at start); making one still checks that its weights were
    trained on that very network file."""
    return [
        name
        for name in advisor_names()
        if name not in PER_NETWORK
        or any(_trained_phases(w) == phases for w in network_weights(name, network))
    ]


def _trained_phases(weights: Path) -> str | None:
    """The phase set weights were trained on (records before --phases: "program"), or None
    when there are none."""
    record = weights.with_suffix(".json")
    if not weights.with_suffix(".pt").is_file() or not record.is_file():
        return None
    return trained_phase_set(json.loads(record.read_text()))


def controller_advisor_names() -> list[str]:
    """What an autopilot or a whole-run controller can name: the advisors and ``auto``, each
    also with emergency service."""
    return [*advisor_names(), *(f"{name}{EMERGENCY}" for name in advisor_names())]


def check_name(name: str, kind: str, emergency: bool = True) -> None:
    """ValueError naming what is valid when ``name`` is no advisor (``kind``: what it is for)."""
    valid = controller_advisor_names() if emergency else advisor_names()
    if name not in valid:
        raise InputError(f"unknown {kind} {name!r}; valid: {', '.join(valid)}")


def reads_emergencies(name: str) -> bool:
    """Whether advisor ``name`` needs the emergency vehicles in its observations."""
    return name.endswith(EMERGENCY)


def plain_advisor(name: str, network: NetworkModel | None) -> str:
    """The registry advisor ``name`` runs on ``network``: without ``+emergency``, and with
    ``auto`` resolved."""
    base = name.removesuffix(EMERGENCY)
    return resolve(network)[0] if base == AUTO else base


def describe(name: str, network: NetworkModel | None) -> str:
    """``name`` as a reader needs it: with ``auto`` spelled out for ``network``
    ("auto+emergency" -> "sotl+emergency (auto)")."""
    if name.removesuffix(EMERGENCY) != AUTO:
        return name
    suffix = EMERGENCY if name.endswith(EMERGENCY) else ""
    return f"{plain_advisor(name, network)}{suffix} (auto)"


def make_advisor(name: str, network: NetworkModel | None = None, **params: object) -> Advisor:
    """New advisor ``name`` for a junction of ``network`` (a per-network advisor loads the
    weights trained on it; ``auto`` runs the one calibrated best on it) built with ``params``
    (the class's constructor arguments). ``<name>+emergency`` wraps it in emergency service."""
    if reads_emergencies(name):
        return EmergencyAware(make_advisor(plain_advisor(name, network), network, **params))
    name = plain_advisor(name, network)
    if is_plugin(name):
        return plugin_factory(name)()
    try:
        factory = ADVISORS[name]
    except KeyError:
        valid = ", ".join(sorted(ADVISORS))
        raise InputError(f"unknown advisor {name!r}; valid names: {valid}") from None
    if name in PER_NETWORK:
        params["network"] = network
    return factory(**params)


def check_advisor(name: str, network: NetworkModel) -> None:
    """ValueError when advisor ``name`` has no weights to run with on ``network`` (the
    message says which exist and how to train them)."""
    name = plain_advisor(name, network)
    if name == "unitsa":
        from advisors.rl.inference import weights_file

        weights_file(unitsa_weights(), name)
    elif name in PER_NETWORK:
        from advisors.rl.baseline_models import shipped_weights

        shipped_weights(name, network)
