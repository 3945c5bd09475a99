"""What ``--controller`` accepts: the signal controllers, then the bundled agent's modes."""

from __future__ import annotations

from advisors.controller import signal_controller_names
from client_examples.modes import MODES


def controller_names() -> list[str]:
    return [*signal_controller_names(), *MODES]  # classical, then RL, then agents


def check_controller(name: str) -> None:
    if name not in controller_names():
        raise ValueError(f"unknown controller {name!r}; valid: {', '.join(controller_names())}")
