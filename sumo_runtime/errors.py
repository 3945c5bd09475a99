"""The project's own errors. ``LalightError`` is the base of every error raised on purpose;
``InputError`` is the user's mistake (the command line reports it as one line, exit 2);
anything else that escapes is a bug or a failure and is reported as such."""

from __future__ import annotations


class LalightError(Exception):
    """An error this project raises on purpose, with a message for people."""


class InputError(LalightError, ValueError):
    """What the user gave is wrong: the message names it and what is valid."""


class SimulationError(LalightError, RuntimeError):
    """SUMO refused to start or failed while running."""


class SumoStartError(SimulationError, InputError):
    """SUMO could not start with what the user gave it (a network, routes, options, a
    display for sumo-gui)."""
